//! Value lists on the command line: `FROM:TO:STEP` (inclusive of TO when it falls on a step) or
//! a comma list `a,b,c`.

/// Largest number of values one range may expand to.
pub const MAX_VALUES: usize = 100_000;

pub fn parse_list(text: &str) -> Result<Vec<f64>, String> {
    let text = text.trim();
    if text.is_empty() {
        return Err("empty list".into());
    }
    if text.contains(':') {
        return parse_range(text);
    }
    text.split(',').map(|p| number(p.trim())).collect()
}

fn number(p: &str) -> Result<f64, String> {
    let v: f64 = p.parse().map_err(|_| format!("'{p}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{p}' is not a finite number"))
    }
}

fn parse_range(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, step] = parts[..] else {
        return Err(format!("'{text}' is not FROM:TO:STEP"));
    };
    let (from, to, step) = (number(from)?, number(to)?, number(step)?);
    if step <= 0.0 {
        return Err(format!("step must be > 0, got {step}"));
    }
    if to < from {
        return Err(format!("TO ({to}) is below FROM ({from})"));
    }
    // tolerate rounding so that 0:350:10 ends on 350
    let count = ((to - from) / step + 1e-9).floor() as usize + 1;
    if count > MAX_VALUES {
        return Err(format!(
            "{count} values, more than the {MAX_VALUES} allowed"
        ));
    }
    Ok((0..count).map(|i| from + i as f64 * step).collect())
}

/// Three comma-separated numbers, e.g. a force demand `X,Y,N`.
pub fn parse_triple(text: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|p| number(p.trim()))
        .collect::<Result<_, _>>()?;
    v.try_into()
        .map_err(|v: Vec<f64>| format!("needs three comma-separated numbers, got {}", v.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        let d = parse_list("0:350:10").unwrap();
        assert_eq!(d.len(), 36);
        assert_eq!(d[35], 350.0);
        assert_eq!(parse_list("6:15:1").unwrap().len(), 10);
        assert_eq!(parse_list("0.5, 7 ,90").unwrap(), vec![0.5, 7.0, 90.0]);
        assert!(parse_list("0:10:0").unwrap_err().contains("step"));
        assert!(parse_list("10:0:1").is_err());
        assert!(parse_list("a,b").unwrap_err().contains("'a'"));
        assert!(parse_list("1,nan").is_err());
        assert!(parse_list("0:1e9:0.001").unwrap_err().contains("more than"));
        assert_eq!(parse_triple("1,-2,0.5").unwrap(), [1.0, -2.0, 0.5]);
        assert!(parse_triple("1,2").is_err());
    }
}
