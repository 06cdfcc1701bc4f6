//! The status bar's messages: each worded when drawn (so it follows a language switch),
//! gone after a few seconds or as soon as what caused it is undone.

use super::i18n::{fill, t};
use crate::model::Scenario;

/// How long a message stays, s.
const SHOW_S: f64 = 8.0;
/// How long a refusal or failure stays, s.
const SHOW_ERROR_S: f64 = 20.0;

/// A value in a message: as it is, or an English key worded when drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// Shown as it is (a number, a path).
    Plain(String),
    /// An English text translated when drawn.
    Key(&'static str),
}

impl Arg {
    fn text(&self) -> String {
        match self {
            Self::Plain(s) => s.clone(),
            Self::Key(k) => t(k).to_owned(),
        }
    }
}

/// One message.
#[derive(Clone, Debug)]
pub struct Message {
    /// The English template (the key of its translation).
    pub key: &'static str,
    /// Its holes.
    pub args: Vec<(&'static str, Arg)>,
    /// A refusal or failure (stays longer, drawn in the error colour).
    pub is_error: bool,
    /// The scenario it is about: the message goes when the scenario changes.
    pub about: Option<Scenario>,
    /// When it was first drawn (UI time, s).
    shown_at: Option<f64>,
}

impl Message {
    /// A message with these holes.
    pub fn new(key: &'static str, args: Vec<(&'static str, Arg)>) -> Self {
        Self { key, args, is_error: false, about: None, shown_at: None }
    }

    /// A refusal or failure.
    pub fn error(key: &'static str, args: Vec<(&'static str, Arg)>) -> Self {
        Self { is_error: true, ..Self::new(key, args) }
    }

    /// The message goes when the scenario is no longer `s`.
    pub fn about(mut self, s: &Scenario) -> Self {
        self.about = Some(s.clone());
        self
    }

    /// The text in the current language.
    pub fn text(&self) -> String {
        let values: Vec<(&str, String)> = self.args.iter().map(|(k, v)| (*k, v.text())).collect();
        let refs: Vec<(&str, &dyn std::fmt::Display)> =
            values.iter().map(|(k, v)| (*k, v as &dyn std::fmt::Display)).collect();
        fill(self.key, &refs)
    }
}

/// The messages of the status bar.
#[derive(Clone, Debug, Default)]
pub struct Messages {
    list: Vec<Message>,
}

impl Messages {
    /// Adds a message (it replaces one with the same template).
    pub fn push(&mut self, m: Message) {
        self.list.retain(|o| o.key != m.key);
        self.list.push(m);
    }

    /// Adds a text already worded (paths, errors worded by their source): it keeps its
    /// language.
    pub fn push_text(&mut self, text: String) {
        self.push(Message::new("{text}", vec![("text", Arg::Plain(text))]));
    }

    /// Drops messages that have aged or whose cause is gone; `now_s` is the UI clock.
    /// Returns the seconds until the next one ages (to repaint then), if any.
    pub fn age(&mut self, now_s: f64, scenario: &Scenario) -> Option<f64> {
        self.list.retain(|m| m.about.as_ref().is_none_or(|s| s == scenario));
        for m in &mut self.list {
            m.shown_at.get_or_insert(now_s);
        }
        let life = |m: &Message| if m.is_error { SHOW_ERROR_S } else { SHOW_S };
        self.list.retain(|m| m.shown_at.is_some_and(|at| now_s - at < life(m)));
        self.list.iter().filter_map(|m| Some(m.shown_at? + life(m) - now_s)).reduce(f64::min)
    }

    /// Drops every message with this template (its cause was undone).
    pub fn clear(&mut self, key: &str) {
        self.list.retain(|m| m.key != key);
    }

    /// The newest message.
    pub fn last(&self) -> Option<&Message> {
        self.list.last()
    }

    /// The texts of all messages in the current language (newest last).
    pub fn texts(&self) -> Vec<String> {
        self.list.iter().map(Message::text).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_age_and_follow_their_cause() {
        let s = Scenario::default();
        let mut m = Messages::default();
        m.push(Message::new("Saved {path}", vec![("path", Arg::Plain("a.json".into()))]));
        m.push(Message::new("Opened a radar channel as the scenario (its unit u: m or mrad)", vec![]).about(&s));
        assert_eq!(m.age(0.0, &s), Some(SHOW_S));
        assert_eq!(m.texts().len(), 2);
        let changed = Scenario { tn_s: 61.0, ..s.clone() };
        m.age(1.0, &changed);
        assert_eq!(m.texts(), vec!["Saved a.json".to_owned()]);
        assert_eq!(m.age(SHOW_S + 0.01, &changed), None);
        assert!(m.last().is_none());
    }
}
