//! A study's variants: axes over the vessel's parameters, linked parameters that move with an
//! axis, and the full-factorial design (every combination, the first axis slowest). Targets read
//! as "at least" a notation.

use serde::{Deserialize, Serialize};

use crate::capability::level1::results::Numbers;

/// One axis: a parameter's path and its values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Axis {
    pub path: String,
    pub values: Vec<f64>,
}

/// A parameter that takes an axis's value (AZ2's power with AZ1's, kept symmetric).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Link {
    pub path: String,
    /// The axis's path it follows.
    pub follows: String,
}

/// The most variants one study may have.
pub const MAX_VARIANTS: usize = 100_000;

/// Why a design cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("a study needs at least one axis")]
    NoAxis,
    #[error("axis '{0}' has no values")]
    Empty(String),
    #[error("axis '{path}': {value} is not a finite number")]
    NotFinite { path: String, value: f64 },
    #[error("'{0}' is varied twice")]
    Twice(String),
    #[error("link '{path}' follows '{follows}', which is not an axis")]
    Unlinked { path: String, follows: String },
    #[error("{count} variants, more than the limit of {MAX_VARIANTS}")]
    TooMany { count: usize },
    #[error("{0} axes, more than a Sobol design's {max} dimensions", max = sobol_burley::NUM_DIMENSIONS)]
    TooManyAxes(usize),
}

/// How a study's variants are chosen.
/// Written as `full`, `sobol:N`, `latin:N` or `tornado`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum Design {
    /// Every combination.
    Full,
    /// N points of an Owen-scrambled Sobol sequence (Burley 2020), each axis taking the value
    /// at position floor(u n) of its n values: space-filling for many axes, every axis's values
    /// in equal shares where n divides N (N a power of 2).
    Sobol(u32),
    /// N points of a Latin hypercube (McKay, Beckman and Conover 1979): each axis's range cut
    /// into N strata, every stratum used once per axis, the strata paired at random (ChaCha8,
    /// seed 0: the same study gives the same variants), each point at its stratum's centre.
    Latin(u32),
    /// One at a time around the base design, for a tornado chart: the base vessel first, then
    /// per axis its least and its greatest value with every other axis at the base's value.
    Tornado,
}

impl std::str::FromStr for Design {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        match text.trim() {
            "full" => Ok(Design::Full),
            "tornado" => Ok(Design::Tornado),
            t => {
                let points = |prefix: &str| {
                    t.strip_prefix(prefix)
                        .and_then(|n| n.parse::<u32>().ok())
                        .filter(|&n| (1..=SOBOL_MAX).contains(&n))
                };
                points("sobol:")
                    .map(Design::Sobol)
                    .or_else(|| points("latin:").map(Design::Latin))
                    .ok_or_else(|| {
                        format!(
                            "'{t}' is not full, tornado, sobol:N or latin:N with N from 1 to {SOBOL_MAX}"
                        )
                    })
            }
        }
    }
}

impl From<Design> for String {
    fn from(design: Design) -> String {
        match design {
            Design::Full => "full".into(),
            Design::Sobol(n) => format!("sobol:{n}"),
            Design::Latin(n) => format!("latin:{n}"),
            Design::Tornado => "tornado".into(),
        }
    }
}

impl TryFrom<String> for Design {
    type Error = String;

    fn try_from(text: String) -> Result<Self, String> {
        text.parse()
    }
}

/// The Sobol sequence's length (the crate's 2^16).
pub const SOBOL_MAX: u32 = 1 << 16;

/// The variants of `design`, each as (path, value) pairs with the links' values after the axes'.
/// `base` is each axis's value in the base vessel (a tornado design's centre).
pub fn variants(
    design: Design,
    axes: &[Axis],
    links: &[Link],
    base: &[f64],
) -> Result<Vec<Vec<(String, f64)>>, DesignError> {
    match design {
        Design::Full => full_factorial(axes, links),
        Design::Sobol(n) => sobol(axes, links, n),
        Design::Latin(n) => latin(axes, links, n),
        Design::Tornado => tornado(axes, links, base),
    }
}

/// `n` points of a Latin hypercube: per axis a random order of the n strata (seed 0).
fn latin(axes: &[Axis], links: &[Link], n: u32) -> Result<Vec<Vec<(String, f64)>>, DesignError> {
    use rand::SeedableRng;
    use rand::seq::SliceRandom;
    check(axes, links)?;
    if n as usize > MAX_VARIANTS {
        return Err(DesignError::TooMany { count: n as usize });
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let strata: Vec<Vec<u32>> = axes
        .iter()
        .map(|_| {
            let mut order: Vec<u32> = (0..n).collect();
            order.shuffle(&mut rng);
            order
        })
        .collect();
    Ok((0..n as usize)
        .map(|i| {
            let chosen: Vec<f64> = axes
                .iter()
                .zip(&strata)
                .map(|(a, order)| {
                    let u = (f64::from(order[i]) + 0.5) / f64::from(n);
                    let k = ((u * a.values.len() as f64) as usize).min(a.values.len() - 1);
                    a.values[k]
                })
                .collect();
            with_links(axes, links, &chosen)
        })
        .collect())
}

/// The base, then per axis its least and greatest value, the others at the base's.
fn tornado(
    axes: &[Axis],
    links: &[Link],
    base: &[f64],
) -> Result<Vec<Vec<(String, f64)>>, DesignError> {
    check(axes, links)?;
    let mut out = vec![with_links(axes, links, base)];
    for (j, axis) in axes.iter().enumerate() {
        let (low, high) = axis.range();
        for end in [low, high] {
            let mut chosen = base.to_vec();
            chosen[j] = end;
            out.push(with_links(axes, links, &chosen));
        }
    }
    Ok(out)
}

impl Axis {
    /// The least and the greatest value.
    pub fn range(&self) -> (f64, f64) {
        let low = self.values.iter().copied().fold(f64::INFINITY, f64::min);
        let high = self
            .values
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        (low, high)
    }
}

/// `n` Sobol points (seed 0: the same study gives the same variants).
fn sobol(axes: &[Axis], links: &[Link], n: u32) -> Result<Vec<Vec<(String, f64)>>, DesignError> {
    check(axes, links)?;
    if axes.len() > sobol_burley::NUM_DIMENSIONS as usize {
        return Err(DesignError::TooManyAxes(axes.len()));
    }
    if n as usize > MAX_VARIANTS {
        return Err(DesignError::TooMany { count: n as usize });
    }
    Ok((0..n)
        .map(|i| {
            let chosen: Vec<f64> = axes
                .iter()
                .enumerate()
                .map(|(d, a)| {
                    let u = f64::from(sobol_burley::sample(i, d as u32, 0));
                    let k = ((u * a.values.len() as f64) as usize).min(a.values.len() - 1);
                    a.values[k]
                })
                .collect();
            with_links(axes, links, &chosen)
        })
        .collect())
}

/// The axes' chosen values and the links' after them.
pub(crate) fn with_links(axes: &[Axis], links: &[Link], chosen: &[f64]) -> Vec<(String, f64)> {
    let mut values: Vec<(String, f64)> = axes
        .iter()
        .zip(chosen)
        .map(|(a, &v)| (a.path.clone(), v))
        .collect();
    for link in links {
        let j = axes.iter().position(|a| a.path == link.follows);
        values.extend(j.map(|j| (link.path.clone(), chosen[j])));
    }
    values
}

/// Every combination of the axes' values (the first axis slowest), each as (path, value) pairs
/// with the links' values after the axes'.
pub fn full_factorial(
    axes: &[Axis],
    links: &[Link],
) -> Result<Vec<Vec<(String, f64)>>, DesignError> {
    check(axes, links)?;
    let count = axes
        .iter()
        .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
        .filter(|&n| n <= MAX_VARIANTS)
        .ok_or(DesignError::TooMany {
            count: axes.iter().map(|a| a.values.len()).product(),
        })?;
    Ok((0..count)
        .map(|mut k| {
            let mut chosen = vec![0.0; axes.len()];
            for (j, axis) in axes.iter().enumerate().rev() {
                chosen[j] = axis.values[k % axis.values.len()];
                k /= axis.values.len();
            }
            with_links(axes, links, &chosen)
        })
        .collect())
}

fn check(axes: &[Axis], links: &[Link]) -> Result<(), DesignError> {
    if axes.is_empty() {
        return Err(DesignError::NoAxis);
    }
    let mut seen = std::collections::HashSet::new();
    for a in axes {
        if a.values.is_empty() {
            return Err(DesignError::Empty(a.path.clone()));
        }
        if let Some(&value) = a.values.iter().find(|v| !v.is_finite()) {
            return Err(DesignError::NotFinite {
                path: a.path.clone(),
                value,
            });
        }
        if !seen.insert(a.path.as_str()) {
            return Err(DesignError::Twice(a.path.clone()));
        }
    }
    for l in links {
        if !axes.iter().any(|a| a.path == l.follows) {
            return Err(DesignError::Unlinked {
                path: l.path.clone(),
                follows: l.follows.clone(),
            });
        }
        if !seen.insert(l.path.as_str()) {
            return Err(DesignError::Twice(l.path.clone()));
        }
    }
    Ok(())
}

/// A notation target read as "at least": `L1(8, 6, 5, 3)`; C and D may be `NA` (no demand).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct NotationTarget {
    pub a: u8,
    pub b: u8,
    pub c: Option<u8>,
    pub d: Option<u8>,
}

impl std::str::FromStr for NotationTarget {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let bad = || format!("'{text}' is not a target like 'L1(8, 6, 5, 3)'");
        let inner = text
            .trim()
            .trim_start_matches("DP capability-")
            .strip_prefix("L1(")
            .or_else(|| {
                text.trim()
                    .trim_start_matches("DP capability-")
                    .strip_prefix("L3(")
            })
            .and_then(|t| t.strip_suffix(')'))
            .ok_or_else(bad)?;
        let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
        let [a, b, c, d] = parts[..] else {
            return Err(bad());
        };
        let number = |p: &str| p.parse::<u8>().ok().filter(|n| *n <= 11).ok_or_else(bad);
        let optional = |p: &str| {
            if p.eq_ignore_ascii_case("NA") {
                Ok(None)
            } else {
                number(p).map(Some)
            }
        };
        Ok(NotationTarget {
            a: number(a)?,
            b: number(b)?,
            c: optional(c)?,
            d: optional(d)?,
        })
    }
}

impl NotationTarget {
    /// Whether `numbers` are at least the target's (a demanded C or D needs failure cases).
    pub fn met_by(&self, numbers: &Numbers) -> bool {
        let at_least = |want: Option<u8>, got: Option<u8>| match want {
            None => true,
            Some(w) => got.is_some_and(|g| g >= w),
        };
        numbers.a >= self.a
            && numbers.b >= self.b
            && at_least(self.c, numbers.c)
            && at_least(self.d, numbers.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_full_factorial_varies_the_last_axis_fastest_and_links_follow() {
        let axes = [
            Axis {
                path: "a".into(),
                values: vec![1.0, 2.0],
            },
            Axis {
                path: "b".into(),
                values: vec![10.0, 20.0, 30.0],
            },
        ];
        let links = [Link {
            path: "c".into(),
            follows: "a".into(),
        }];
        let v = full_factorial(&axes, &links).unwrap();
        assert_eq!(v.len(), 6);
        assert_eq!(
            v[4],
            vec![("a".into(), 2.0), ("b".into(), 20.0), ("c".into(), 2.0)]
        );
        let bad = [Link {
            path: "c".into(),
            follows: "z".into(),
        }];
        assert!(full_factorial(&axes, &bad).is_err());
        let huge = vec![
            Axis {
                path: "x".into(),
                values: vec![0.0; 1000],
            },
            Axis {
                path: "y".into(),
                values: vec![0.0; 1000],
            },
        ];
        assert_eq!(
            full_factorial(&huge, &[]).unwrap_err().to_string(),
            "1000000 variants, more than the limit of 100000"
        );
    }

    #[test]
    fn a_sobol_design_gives_every_axis_its_values_in_equal_shares() {
        let axis = |p: &str, n: usize| Axis {
            path: p.into(),
            values: (0..n).map(|k| k as f64).collect(),
        };
        let axes = [axis("a", 16), axis("b", 4), axis("c", 8)];
        let v = variants(Design::Sobol(16), &axes, &[], &[]).unwrap();
        assert_eq!(v.len(), 16);
        for (j, n) in [(0, 16), (1, 4), (2, 8)] {
            let mut counts = vec![0; n];
            for point in &v {
                counts[point[j].1 as usize] += 1;
            }
            assert!(counts.iter().all(|&c| c == 16 / n), "axis {j}: {counts:?}");
        }
        // the same design again is the same variants; the points are not a grid's diagonal
        assert_eq!(v, variants(Design::Sobol(16), &axes, &[], &[]).unwrap());
        assert!(v.iter().any(|p| p[1].1 as usize != p[0].1 as usize / 4));
        assert_eq!("sobol:64".parse::<Design>(), Ok(Design::Sobol(64)));
        assert!("sobol:0".parse::<Design>().is_err() && "latin".parse::<Design>().is_err());
        // a Latin hypercube of 8 points on axes of 8 and 4 values: each value of the first once,
        // each of the second twice, and the same points again
        let lhs = variants(Design::Latin(8), &[axis("a", 8), axis("b", 4)], &[], &[]).unwrap();
        for (j, n) in [(0, 8), (1, 4)] {
            let mut counts = vec![0; n];
            for point in &lhs {
                counts[point[j].1 as usize] += 1;
            }
            assert!(counts.iter().all(|&c| c == 8 / n), "axis {j}: {counts:?}");
        }
        let again = variants(Design::Latin(8), &[axis("a", 8), axis("b", 4)], &[], &[]).unwrap();
        assert_eq!(lhs, again);
        assert_eq!("latin:8".parse::<Design>(), Ok(Design::Latin(8)));
        // a tornado: the base, then each axis at its ends with the other at the base
        let t = variants(Design::Tornado, &axes[..2], &[], &[5.0, 1.0]).unwrap();
        let pairs = |v: &Vec<(String, f64)>| v.iter().map(|p| p.1).collect::<Vec<_>>();
        let t: Vec<Vec<f64>> = t.iter().map(pairs).collect();
        assert_eq!(
            t,
            vec![
                vec![5.0, 1.0],
                vec![0.0, 1.0],
                vec![15.0, 1.0],
                vec![5.0, 0.0],
                vec![5.0, 3.0]
            ]
        );
        assert_eq!("tornado".parse::<Design>(), Ok(Design::Tornado));
    }

    #[test]
    fn targets_read_as_at_least() {
        let t: NotationTarget = "L1(8, 6, 5, 3)".parse().unwrap();
        let n = |a, b, c, d| Numbers { a, b, c, d };
        assert!(t.met_by(&n(8, 6, Some(5), Some(3))));
        assert!(t.met_by(&n(9, 7, Some(6), Some(4))));
        assert!(!t.met_by(&n(8, 6, Some(5), Some(2))));
        assert!(!t.met_by(&n(8, 6, None, None)));
        let na: NotationTarget = "L1(8, 6, NA, NA)".parse().unwrap();
        assert!(na.met_by(&n(8, 6, None, None)));
        assert!("L1(8, 6, 5)".parse::<NotationTarget>().is_err());
    }
}
