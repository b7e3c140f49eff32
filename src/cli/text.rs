//! Text for the terminal: a scene's name or a path may hold control characters (an escape
//! sequence would recolour or clear the screen), which are printed escaped.

use std::borrow::Cow;

/// `s` with every control character escaped (`\n`, `\u{1b}`), for a one-line name.
pub(super) fn one_line(s: &str) -> Cow<'_, str> {
    escape(s, |_| true)
}

/// `s` with every control character but the line break escaped, for a message.
pub(super) fn message(s: &str) -> Cow<'_, str> {
    escape(s, |c| c != '\n')
}

fn escape(s: &str, escaped: impl Fn(char) -> bool) -> Cow<'_, str> {
    let bad = |c: char| c.is_control() && escaped(c);
    if !s.chars().any(bad) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if bad(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(
            one_line("log \u{1b}[2J\tat 20 km/h\n"),
            "log \\u{1b}[2J\\tat 20 km/h\\n"
        );
        assert_eq!(message("a\nb\u{7}"), "a\nb\\u{7}");
        assert!(matches!(one_line("plain ünïcode"), Cow::Borrowed(_)));
    }
}
