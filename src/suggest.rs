//! "Did you mean": the valid name nearest to a mistyped one, for every error that lists what
//! is allowed.

/// Similarity (Jaro–Winkler, 0..1) above which a candidate counts as a likely typo.
const MIN_SIMILARITY: f64 = 0.7;

/// The candidate nearest to `word` by Jaro–Winkler similarity, when similar enough.
pub(crate) fn nearest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::jaro_winkler(word, c), c))
        .filter(|(score, _)| *score > MIN_SIMILARITY)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}
