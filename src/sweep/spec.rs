//! The command-line text of a sweep: an [`Axis`] (`KEY=START:STOP:STEP` or `KEY=a,b,c`) and a
//! [`Shard`] (`I/N`).

use super::{SweepError, MAX_POINTS};
use std::ops::Range;

/// One swept key and its values, in sweep order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted scene key, such as `run.speed_kmh`.
    pub key: String,
    /// The values, in order.
    pub values: Vec<f64>,
}

/// Rounds to 12 significant digits, so `0.05 + 3 × 0.05` is 0.2, not 0.20000000000000004.
fn tidy(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    format!("{v:.11e}").parse().unwrap_or(v)
}

fn parse_number(spec: &str, what: &str, text: &str) -> Result<f64, SweepError> {
    let t = text.trim();
    let v: f64 = t.parse().map_err(|_| SweepError::Syntax {
        spec: spec.to_string(),
        why: format!("{what} `{t}` is not a number"),
    })?;
    if !v.is_finite() {
        return Err(SweepError::Syntax {
            spec: spec.to_string(),
            why: format!("{what} `{t}` is not a finite number"),
        });
    }
    Ok(v)
}

fn syntax(spec: &str, why: &str) -> SweepError {
    SweepError::Syntax {
        spec: spec.to_string(),
        why: why.to_string(),
    }
}

impl Axis {
    /// Parses `KEY=START:STOP:STEP`, `KEY=a,b,c` or `KEY=a`.
    ///
    /// A range runs from START toward STOP by STEP and includes STOP when it lands on it
    /// (within 1e-9 of a step). The step must not be 0 and must point from START to STOP
    /// (negative for a falling range); START = STOP gives one value.
    pub fn parse(spec: &str) -> Result<Axis, SweepError> {
        let (key, values) = spec
            .split_once('=')
            .ok_or_else(|| syntax(spec, "no `=` between the key and its values"))?;
        let key = key.trim();
        if key.is_empty() {
            return Err(syntax(spec, "the key is empty"));
        }
        if key.split('.').any(|s| s.trim().is_empty()) {
            return Err(syntax(spec, "the key has an empty part between dots"));
        }
        if key.chars().any(char::is_whitespace) {
            return Err(syntax(spec, "the key contains a space"));
        }
        let values = values.trim();
        if values.is_empty() {
            return Err(syntax(spec, "no values after `=`"));
        }
        let values = if values.contains(':') {
            range_values(spec, key, values)?
        } else {
            list_values(spec, values)?
        };
        Ok(Axis {
            key: key.to_string(),
            values,
        })
    }
}

/// The values of the range `START:STOP:STEP` of `key` in the argument `spec`.
fn range_values(spec: &str, key: &str, range: &str) -> Result<Vec<f64>, SweepError> {
    if range.contains(',') {
        return Err(syntax(spec, "mixes a range `:` and a list `,`"));
    }
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(syntax(
            spec,
            &format!(
                "a range has three parts START:STOP:STEP, this has {}",
                parts.len()
            ),
        ));
    }
    let start = parse_number(spec, "START", parts[0])?;
    let stop = parse_number(spec, "STOP", parts[1])?;
    let step = parse_number(spec, "STEP", parts[2])?;
    let range_err = |why: String| SweepError::Range {
        key: key.to_string(),
        range: range.to_string(),
        why,
    };
    if step == 0.0 {
        return Err(range_err("the step is 0; it must not be".into()));
    }
    let span = stop - start;
    if span != 0.0 && span.signum() != step.signum() {
        return Err(range_err(format!(
            "the step {step} goes away from STOP {stop} (START {start}); use a step of {}",
            -step
        )));
    }
    let steps = span / step;
    if steps > (MAX_POINTS - 1) as f64 {
        return Err(range_err(format!(
            "{steps:.0} steps, over the limit of {MAX_POINTS} points"
        )));
    }
    let n = (steps + 1e-9).floor() as usize + 1;
    Ok((0..n).map(|i| tidy(start + i as f64 * step)).collect())
}

/// The values of the list `a,b,c` in the argument `spec`.
fn list_values(spec: &str, list: &str) -> Result<Vec<f64>, SweepError> {
    list.split(',')
        .enumerate()
        .map(|(i, t)| parse_number(spec, &format!("value {}", i + 1), t))
        .collect()
}

/// A part of the points for a job array: the `index`-th (from 1) of `count` equal contiguous
/// parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, from 1.
    pub index: usize,
    /// How many parts.
    pub count: usize,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Parses `I/N` with 1 ≤ I ≤ N.
    pub fn parse(spec: &str) -> Result<Shard, SweepError> {
        let err = |why: &str| SweepError::Shard {
            spec: spec.to_string(),
            why: why.to_string(),
        };
        let (i, n) = spec.split_once('/').ok_or_else(|| err("no `/`"))?;
        let index: usize = i
            .trim()
            .parse()
            .map_err(|_| err("I is not a whole number"))?;
        let count: usize = n
            .trim()
            .parse()
            .map_err(|_| err("N is not a whole number"))?;
        if count == 0 {
            return Err(err("N is 0"));
        }
        if index == 0 || index > count {
            return Err(err("I is out of 1..=N (shards count from 1)"));
        }
        Ok(Shard { index, count })
    }

    /// The point indices of this shard among `points`: `[(I−1)·P/N, I·P/N)`. The shards
    /// 1..=N tile `0..points` in order; their sizes differ by at most one.
    pub fn range(&self, points: usize) -> Range<usize> {
        let at = |i: usize| (i as u128 * points as u128 / self.count as u128) as usize;
        at(self.index - 1)..at(self.index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        let a = Axis::parse("obstacle.0.diameter_m=0.05:0.40:0.05").unwrap();
        assert_eq!(a.key, "obstacle.0.diameter_m");
        assert_eq!(a.values, vec![0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]);
        assert_eq!(
            Axis::parse("k=10:5:-2.5").unwrap().values,
            vec![10.0, 7.5, 5.0]
        );
        assert_eq!(
            Axis::parse("k=1:2:0.3").unwrap().values,
            vec![1.0, 1.3, 1.6, 1.9]
        );
        assert_eq!(Axis::parse("k=3:3:1").unwrap().values, vec![3.0]);
        assert_eq!(
            Axis::parse("k = 1, 2.5 ,4").unwrap().values,
            vec![1.0, 2.5, 4.0]
        );
        for bad in [
            "k",
            "=1",
            "k=",
            "k=1:2",
            "k=a:2:1",
            "k=1,x",
            "k=1:2:1,3",
            "a..b=1",
            "k=inf",
        ] {
            assert!(
                matches!(Axis::parse(bad), Err(SweepError::Syntax { .. })),
                "{bad}"
            );
        }
        for bad in ["k=1:2:0", "k=5:1:1", "k=1:5:-1", "k=0:1e9:1e-9"] {
            assert!(
                matches!(Axis::parse(bad), Err(SweepError::Range { .. })),
                "{bad}"
            );
        }
    }

    #[test]
    fn shards_tile_the_points_in_order() {
        for points in [0, 1, 5, 20, 97] {
            for count in 1..=9 {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.range(points);
                    assert_eq!(r.start, next);
                    assert!(r.len() <= points / count + 1);
                    next = r.end;
                }
                assert_eq!(next, points);
            }
        }
        assert_eq!(Shard::parse("2/8").unwrap(), Shard { index: 2, count: 8 });
        for bad in ["0/3", "4/3", "1/0", "x/2", "1-2", "1/"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
