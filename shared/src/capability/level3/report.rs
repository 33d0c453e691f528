//! The study's report: per condition (intact, each redundancy group lost) the numbers and
//! limiting winds per direction, the worst case, DP capability-L3(A, B, C, D), the statistics
//! at the limit, and the study put together from its searches.

use super::*;

/// One condition over all directions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Condition {
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Failure {
    pub group: String,
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
    /// Per direction, the worst realisation's transient at the limit.
    pub transients: Vec<Option<FailureOutcome>>,
}

impl Level3Failure {
    /// (group, DP number, limiting wind) per direction: what the combined worst case reads.
    pub fn curve(&self) -> (&str, &[u8], &[f64]) {
        (&self.group, &self.dp_number, &self.limit_wind_mps)
    }
}

/// The `dpcap level3` JSON: as `dpcap level1`'s, plus statistics per case and direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Report {
    pub vessel: String,
    pub froude_scale: f64,
    pub directions_deg: Vec<f64>,
    /// e.g. "DP capability-L3(10, 8, 6, 4)"
    pub notation: String,
    pub numbers: crate::capability::level1::capability::Numbers,
    pub intact: Level3Condition,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failures: Option<Vec<Level3Failure>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_case: Option<WorstCase>,
    /// Per case ("intact" and each group) and direction: the deviation statistics of the worst
    /// realisation at the limiting wind (null where nothing holds).
    pub statistics: std::collections::BTreeMap<String, Vec<Option<DeviationStatistics>>>,
    pub options: Level3Options,
    /// Runs simulated, and their simulated time, s.
    pub runs: usize,
    pub simulated_s: f64,
}

impl Level3Report {
    /// One row per direction: intact, each group, the worst case, and the intact statistics.
    pub fn to_csv(&self) -> String {
        let r = self;
        let mut header = vec![
            "direction_deg".to_string(),
            "intact_dp_number".into(),
            "intact_limit_wind_mps".into(),
        ];
        let failures = r.failures.as_deref().unwrap_or(&[]);
        for f in failures {
            // as `dpcap level1`'s columns
            header.push(csv_field(&format!("{}_dp_number", f.group)));
            header.push(csv_field(&format!("{}_limit_wind_mps", f.group)));
        }
        if r.worst_case.is_some() {
            header.extend(
                ["worst_dp_number", "worst_limit_wind_mps", "worst_group"].map(String::from),
            );
        }
        header.extend(
            [
                "intact_position_mean_m",
                "intact_position_std_m",
                "intact_position_max_m",
                "intact_heading_mean_deg",
                "intact_heading_std_deg",
                "intact_heading_min_deg",
                "intact_heading_max_deg",
            ]
            .map(String::from),
        );
        let mut s = header.join(",") + "\n";
        let stats = r.statistics.get("intact");
        for (k, d) in r.directions_deg.iter().enumerate() {
            let mut row = vec![
                d.to_string(),
                r.intact.dp_number[k].to_string(),
                format!("{:.2}", r.intact.limit_wind_mps[k]),
            ];
            for f in failures {
                row.push(f.dp_number[k].to_string());
                row.push(format!("{:.2}", f.limit_wind_mps[k]));
            }
            if let Some(w) = &r.worst_case {
                row.push(w.dp_number[k].to_string());
                row.push(format!("{:.2}", w.limit_wind_mps[k]));
                row.push(csv_field(&w.group[k]));
            }
            match stats.and_then(|s| s[k]) {
                Some(st) => row.extend(
                    [
                        st.position_m.mean,
                        st.position_m.std,
                        st.position_m.max,
                        st.heading_deg.mean,
                        st.heading_deg.std,
                        st.heading_deg.min,
                        st.heading_deg.max,
                    ]
                    .map(|v| format!("{v:.3}")),
                ),
                None => row.extend(std::iter::repeat_n(String::new(), 7)),
            }
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    }
}

/// The conditions of a study: intact, then each redundancy group when `failures`.
pub fn conditions(vessel: &Vessel, failures: bool) -> Vec<Option<String>> {
    let mut all = vec![None];
    if failures && let Some(p) = &vessel.power {
        all.extend(p.redundancy_groups.iter().map(|g| Some(g.name.clone())));
    }
    all
}

/// The start guess per direction: the Level 1 intact number (without its 1.25 factor Level 3
/// usually holds as much or more), 5 without Level 1 data.
pub fn start_numbers(vessel: &Vessel, directions_deg: &[f64]) -> Vec<u8> {
    let options = crate::capability::level1::capability::Level1Options {
        directions_deg: directions_deg.to_vec(),
        ..Default::default()
    };
    match crate::capability::level1::capability::level1(vessel, &options) {
        Ok(report) => report.intact.dp_number,
        Err(_) => vec![5; directions_deg.len()],
    }
}

/// The report from every (condition, direction) limit; `limits[c][k]` for condition c of
/// [`conditions`] and direction k.
pub fn report(
    vessel: &Vessel,
    options: &Level3Options,
    conditions: &[Option<String>],
    limits: &[Vec<DirectionLimit>],
) -> Level3Report {
    let dirs = &options.directions_deg;
    let numbers = |l: &[DirectionLimit]| l.iter().map(|d| d.dp_number).collect::<Vec<_>>();
    let winds = |l: &[DirectionLimit]| l.iter().map(|d| d.limit_wind_mps).collect::<Vec<_>>();
    let intact = Level3Condition {
        dp_number: numbers(&limits[0]),
        limit_wind_mps: winds(&limits[0]),
    };
    let failures: Vec<Level3Failure> = conditions[1..]
        .iter()
        .zip(&limits[1..])
        .map(|(g, l)| Level3Failure {
            group: g.clone().unwrap_or_default(),
            dp_number: numbers(l),
            limit_wind_mps: winds(l),
            transients: l.iter().map(|d| d.transient.clone()).collect(),
        })
        .collect();
    let worst = combined_worst_case(failures.iter().map(Level3Failure::curve));
    let n = notation(
        dirs,
        &intact.dp_number,
        worst.as_ref().map(|w| w.dp_number.as_slice()),
    );
    let mut statistics = std::collections::BTreeMap::new();
    for (g, l) in conditions.iter().zip(limits) {
        statistics.insert(
            g.clone().unwrap_or_else(|| "intact".into()),
            l.iter().map(|d| d.statistics).collect(),
        );
    }
    let all_runs = limits.iter().flatten().flat_map(|d| &d.cases);
    Level3Report {
        vessel: vessel.name.clone(),
        froude_scale: vessel.froude_scale,
        directions_deg: dirs.clone(),
        notation: n.label(3),
        numbers: n.into(),
        intact,
        failures: options.failures.then_some(failures),
        worst_case: if options.failures { worst } else { None },
        statistics,
        options: options.clone(),
        runs: all_runs.clone().count(),
        simulated_s: all_runs.map(|c| c.simulated_s).sum(),
    }
}

/// The whole study on the calling thread (`parallel::level3` for all cores).
pub fn level3(vessel: &Vessel, options: &Level3Options) -> Result<Level3Report, SimulationError> {
    let r = options.resolve(vessel);
    let conditions = conditions(vessel, options.failures);
    let starts = start_numbers(vessel, &options.directions_deg);
    let mut limits = vec![];
    for group in &conditions {
        let mut per_direction = vec![];
        for (k, &d) in options.directions_deg.iter().enumerate() {
            per_direction.push(search_direction(
                d,
                group.as_deref(),
                starts[k],
                options.seeds,
                &r,
                |batch| run_until_lost(batch, |c| run_case(vessel, options, &r, c)),
            )?);
        }
        limits.push(per_direction);
    }
    Ok(report(vessel, options, &conditions, &limits))
}
