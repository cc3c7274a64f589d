//! Criterion's results: the median of a benchmark, per element of its
//! throughput, from `target/criterion/<id>/new/{estimates,benchmark}.json`.
//! A few lines of scanning instead of a JSON library: the files are
//! criterion's own, with fixed keys.

use std::fs;
use std::path::Path;

/// A benchmark's median and its 95 % confidence interval, per element
/// (ns).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// Median (ns per element).
    pub median: f64,
    /// Lower bound of the median's confidence interval.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

/// The number after `"key":` at or after `from` in `s`.
fn number_after(s: &str, key: &str, from: usize) -> Option<(f64, usize)> {
    let pat = format!("\"{key}\":");
    let at = from + s.get(from..)?.find(&pat)? + pat.len();
    let rest = &s[at..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
        .unwrap_or(rest.len());
    Some((rest[..end].trim().parse().ok()?, at + end))
}

/// The median of `estimates.json` text: `(median, lower, upper)` per
/// iteration.
#[must_use]
pub fn parse_median(estimates: &str) -> Option<(f64, f64, f64)> {
    let start = estimates.find("\"median\":")?;
    let (lower, _) = number_after(estimates, "lower_bound", start)?;
    let (upper, _) = number_after(estimates, "upper_bound", start)?;
    let (median, _) = number_after(estimates, "point_estimate", start)?;
    Some((median, lower, upper))
}

/// The element count of `benchmark.json` text (1 without a throughput).
#[must_use]
pub fn parse_elements(benchmark: &str) -> f64 {
    benchmark
        .find("\"Elements\":")
        .and_then(|i| number_after(benchmark, "Elements", i))
        .map_or(1.0, |(n, _)| n)
}

/// The estimate of benchmark `id` (`group/function/parameter`) under the
/// criterion directory `root`, per element; `None` if it did not run.
#[must_use]
pub fn read(root: &Path, id: &str) -> Option<Estimate> {
    let dir = root.join(id).join("new");
    let est = fs::read_to_string(dir.join("estimates.json")).ok()?;
    let (median, lower, upper) = parse_median(&est)?;
    let n = fs::read_to_string(dir.join("benchmark.json"))
        .map(|b| parse_elements(&b))
        .unwrap_or(1.0);
    Some(Estimate {
        median: median / n,
        lower: lower / n,
        upper: upper / n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_criterion_files() {
        let est = r#"{"mean":{"confidence_interval":{"confidence_level":0.95,"lower_bound":1.0,"upper_bound":3.0},"point_estimate":2.0,"standard_error":0.1},"median":{"confidence_interval":{"confidence_level":0.95,"lower_bound":10240.5,"upper_bound":10300.0},"point_estimate":1.024e4,"standard_error":3.0},"median_abs_dev":{"confidence_interval":{"confidence_level":0.95,"lower_bound":0.0,"upper_bound":1.0},"point_estimate":0.5,"standard_error":0.1}}"#;
        assert_eq!(parse_median(est), Some((10240.0, 10240.5, 10300.0)));
        let bench = r#"{"group_id":"g","function_id":"f","value_str":"f64","throughput":{"Elements":1024},"full_id":"g/f/f64"}"#;
        assert_eq!(parse_elements(bench), 1024.0);
        assert_eq!(parse_elements(r#"{"throughput":null}"#), 1.0);
    }
}
