//! The interface in English and Ukrainian, switchable at run time.
//!
//! Every string the interface shows goes through [`t`]: the English text is the key, and
//! the Ukrainian tables (`uk_*.rs`) map it to its translation. Templates carry named
//! holes (`{n}`) filled with [`fill`]. A lookup that misses in Ukrainian falls back to the
//! English text and is recorded, so the UI tests can walk every view and fail on it.
//!
//! The Ukrainian terms follow the paper: ПВПЗ (повільно змінні похибки вимірювань),
//! фіксована вибірка, рекурентне згладжування, інтервал кореляції, темп зондування.

mod uk_budget;
mod uk_figures;
mod uk_layout;
mod uk_main;
mod uk_paper;
mod uk_plan_sweep;
mod uk_state;
mod uk_views;

use std::cell::{Cell, RefCell};
use std::collections::{BTreeSet, HashMap};
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

/// An interface language.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Lang {
    /// English.
    #[default]
    En,
    /// Ukrainian.
    Uk,
}

impl Lang {
    /// Both languages, in menu order.
    pub const ALL: [Self; 2] = [Self::En, Self::Uk];

    /// The language's own name.
    pub fn native_name(self) -> &'static str {
        match self {
            Self::En => "English",
            Self::Uk => "Українська",
        }
    }

    /// The code used in links (`lang=uk`).
    pub fn code(self) -> &'static str {
        match self {
            Self::En => "en",
            Self::Uk => "uk",
        }
    }

    /// From a link code.
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.code() == code)
    }
}

thread_local! {
    // The UI runs on one thread; each UI test has its own.
    static CURRENT: Cell<Lang> = const { Cell::new(Lang::En) };
    static MISSING: RefCell<BTreeSet<String>> = const { RefCell::new(BTreeSet::new()) };
}

/// Sets the language of this thread's interface (called at the start of every frame).
pub fn set_lang(lang: Lang) {
    CURRENT.with(|c| c.set(lang));
}

/// The language of this thread's interface.
pub fn lang() -> Lang {
    CURRENT.with(Cell::get)
}

/// All Ukrainian tables, merged.
fn uk_table() -> &'static HashMap<&'static str, &'static str> {
    static TABLE: OnceLock<HashMap<&'static str, &'static str>> = OnceLock::new();
    TABLE.get_or_init(|| uk_entries().collect())
}

/// Every (English, Ukrainian) pair of the tables, duplicates included (for the tests).
pub fn uk_entries() -> impl Iterator<Item = (&'static str, &'static str)> {
    [
        uk_main::UK,
        uk_views::UK,
        uk_plan_sweep::UK,
        uk_paper::UK,
        uk_state::UK,
        uk_layout::UK,
        uk_figures::UK,
        uk_budget::UK,
    ]
    .into_iter()
    .flatten()
    .copied()
}

/// The text in the current language; `en` is the English text and the key.
pub fn t(en: &str) -> &str {
    match lang() {
        Lang::En => en,
        Lang::Uk => match uk_table().get(en) {
            Some(uk) => uk,
            None => {
                MISSING.with(|m| m.borrow_mut().insert(en.to_owned()));
                en
            }
        },
    }
}

/// A translated template with its `{name}` holes filled.
pub fn fill(en_template: &str, values: &[(&str, &dyn std::fmt::Display)]) -> String {
    let mut out = t(en_template).to_owned();
    for (name, value) in values {
        out = out.replace(&format!("{{{name}}}"), &value.to_string());
    }
    out
}

/// The keys that missed in Ukrainian on this thread since the last call (and clears them).
pub fn take_missing() -> BTreeSet<String> {
    MISSING.with(|m| std::mem::take(&mut *m.borrow_mut()))
}

/// A scenario error in the current language: the field keeps its code name.
pub fn scenario_error(e: &crate::model::ScenarioError) -> String {
    format!("{} = {}: {}", e.field, e.value, t(e.range))
}
