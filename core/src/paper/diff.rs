//! What a correction changed: the characters of the printed and the corrected form that
//! are not in their longest common subsequence (so the Paper view can colour them).

/// A run of text, changed or kept.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Run {
    /// The text.
    pub text: String,
    /// Outside the common subsequence (removed from the printed form, or added in the
    /// corrected one).
    pub changed: bool,
}

/// The text in clusters: a character with the combining marks after it (`U̇` stays whole).
fn clusters(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for c in text.chars() {
        let combining = ('\u{0300}'..='\u{036F}').contains(&c);
        match out.last_mut() {
            Some(last) if combining => last.push(c),
            _ => out.push(c.to_string()),
        }
    }
    out
}

/// The runs of `printed` and of `corrected`, marking what differs (character by character,
/// a base character and its combining marks as one; longest common subsequence).
pub fn diff(printed: &str, corrected: &str) -> (Vec<Run>, Vec<Run>) {
    let a = clusters(printed);
    let b = clusters(corrected);
    let (n, m) = (a.len(), b.len());
    // lcs[i][j]: length of the LCS of a[i..] and b[j..], row-major with stride m + 1.
    let stride = m + 1;
    let mut lcs = vec![0u32; (n + 1) * stride];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            lcs[i * stride + j] = if a[i] == b[j] {
                lcs[(i + 1) * stride + j + 1] + 1
            } else {
                lcs[(i + 1) * stride + j].max(lcs[i * stride + j + 1])
            };
        }
    }
    let (mut changed_a, mut changed_b) = (vec![true; n], vec![true; m]);
    let (mut i, mut j) = (0, 0);
    while i < n && j < m {
        if a[i] == b[j] {
            changed_a[i] = false;
            changed_b[j] = false;
            i += 1;
            j += 1;
        } else if lcs[(i + 1) * stride + j] >= lcs[i * stride + j + 1] {
            i += 1;
        } else {
            j += 1;
        }
    }
    (runs(&a, &changed_a), runs(&b, &changed_b))
}

fn runs(clusters: &[String], changed: &[bool]) -> Vec<Run> {
    let mut out: Vec<Run> = Vec::new();
    for (c, &ch) in clusters.iter().zip(changed) {
        match out.last_mut() {
            Some(run) if run.changed == ch => run.text.push_str(c),
            _ => out.push(Run { text: c.clone(), changed: ch }),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn changed(runs: &[Run]) -> String {
        runs.iter().filter(|r| r.changed).map(|r| r.text.as_str()).collect::<Vec<_>>().join("|")
    }

    #[test]
    fn marks_exactly_what_the_correction_changed() {
        // Eq. 3's Ψ12: a minus added, the square removed.
        let (p, c) = diff("2σ²(1 − 2t/T)²/T", "−2σ²(1 − 2t/T)/T");
        assert_eq!(changed(&p), "²");
        assert_eq!(changed(&c), "−");
        // Runs put back together give the texts.
        assert_eq!(p.iter().map(|r| r.text.as_str()).collect::<String>(), "2σ²(1 − 2t/T)²/T");
        assert_eq!(c.iter().map(|r| r.text.as_str()).collect::<String>(), "−2σ²(1 − 2t/T)/T");
    }

    #[test]
    fn a_combining_dot_stays_on_its_letter() {
        // The rate line: `ΔU_ам` becomes `ΔU̇`: the dotted U replaces the U, never a bare dot.
        let (p, c) = diff("ΔU_ам(t)", "ΔU\u{307}(t)");
        assert_eq!(changed(&p), "U_ам");
        assert_eq!(changed(&c), "U\u{307}");
    }

    #[test]
    fn identical_and_disjoint_texts() {
        let (p, c) = diff("abc", "abc");
        assert!(p.iter().chain(&c).all(|r| !r.changed));
        let (p, c) = diff("ab", "xy");
        assert_eq!((changed(&p), changed(&c)), ("ab".to_owned(), "xy".to_owned()));
        let (p, c) = diff("", "x");
        assert!(p.is_empty() && changed(&c) == "x");
    }
}
