//! Built-in sites: published, cited sea-state tables compiled into the crate, so operability
//! can be asked of a vessel on a fresh machine (`dpcap operability --site NAME`).
//!
//! Each is Bales (1983)'s open-ocean annual sea-state occurrence table for one ocean
//! (`shared/data/bales-1983-open-ocean-sea-states.csv`): a cell per sea state with its mean Hs,
//! its most probable modal period as Tp and its mean sustained wind. Readings:
//! - the table's winds are at 19.5 m; the table's own power law (exponent 1/7) takes them to
//!   the 10 m of the weather state; they are taken as the 1-hour mean the model's wind is;
//! - the table gives no current: a cell takes its wind's current from the site relation
//!   (Table 2-1: 0.75 m/s from Beaufort 4 on), as any scatter cell without one does;
//! - the table has no directions: wind, waves and current are collinear and the headings are
//!   relative to the weather;
//! - an open figure (">14" m, ">63" kn, "<0.05" %) enters as its bound: the cell beyond sea
//!   state 8 is read at its least severe (Hs 14 m, 63 kn, in its 20 s swell) and counted at its
//!   largest probability (0.05 % in the North Atlantic, 0.1 % in the North Pacific), so that is
//!   as much as it can flatter a share.

use crate::base::data::{BALES_1983, SeaStateRow};
use crate::base::units::MPS_PER_KNOT;
use crate::capability::site::scatter::Cell;

/// The height the table's winds are given at, m.
const TABLE_WIND_HEIGHT_M: f64 = 19.5;
/// The weather state's wind height, m.
const WIND_HEIGHT_M: f64 = 10.0;

/// A built-in site.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltinSite {
    pub name: &'static str,
    pub title: &'static str,
    /// The citation, shown wherever its results are.
    pub source: &'static str,
    pub cells: Vec<Cell>,
}

const SOURCE: &str = "S. L. Bales (1983), Designing ships to the natural environment, Naval \
    Engineers Journal 95(2), 31-40: open-ocean annual sea state occurrences, as reproduced in \
    Journee and Massie, Offshore Hydromechanics (TU Delft, 2001)";

/// The built-in sites' names and titles.
pub const BUILTIN_SITES: [(&str, &str); 2] = [
    (
        "north-atlantic",
        "Open-ocean North Atlantic, annual sea states (Bales 1983)",
    ),
    (
        "north-pacific",
        "Open-ocean North Pacific, annual sea states (Bales 1983)",
    ),
];

/// The table's wind at 19.5 m (kn) at 10 m (m/s): V2 = V1 (h2 / 19.5)^(1/7), the table's note.
pub fn wind_at_10m(wind_kn_at_19_5m: f64) -> f64 {
    wind_kn_at_19_5m * MPS_PER_KNOT * (WIND_HEIGHT_M / TABLE_WIND_HEIGHT_M).powf(1.0 / 7.0)
}

fn cell(row: &SeaStateRow) -> Option<Cell> {
    // the calm sea states have no period and no probability
    let tp_s = row.tp_s?;
    Some(Cell {
        hs_m: row.hs_mean_m,
        tp_s,
        probability: row.probability_pct,
        wind_mps: Some(wind_at_10m(row.wind_mean_kn)),
        current_mps: None,
        from_deg: None,
        month: None,
    })
}

/// A built-in site by name (`BUILTIN_SITES`).
pub fn builtin_site(name: &str) -> Option<BuiltinSite> {
    let &(name, title) = BUILTIN_SITES.iter().find(|(n, _)| *n == name)?;
    let cells = BALES_1983
        .iter()
        .filter(|r| r.ocean == name)
        .filter_map(cell)
        .collect();
    Some(BuiltinSite {
        name,
        title,
        source: SOURCE,
        cells,
    })
}

/// The names, for an error that lists them.
pub fn builtin_site_names() -> String {
    BUILTIN_SITES.map(|(n, _)| n).join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_site_sums_to_its_year_within_the_tables_rounding() {
        for (name, _) in BUILTIN_SITES {
            let site = builtin_site(name).unwrap();
            assert_eq!(site.cells.len(), 8, "{name}");
            let total: f64 = site.cells.iter().map(|c| c.probability).sum();
            // eight figures rounded to 0.1 %, and the open "<0.05" at its bound
            assert!((total - 100.0).abs() <= 0.25, "{name}: {total}");
        }
        let atlantic: f64 = builtin_site("north-atlantic")
            .unwrap()
            .cells
            .iter()
            .map(|c| c.probability)
            .sum();
        assert!((atlantic - 99.85).abs() < 1e-9);
        assert!(builtin_site("south-atlantic").is_none());
    }

    #[test]
    fn the_tables_winds_come_down_to_10_m() {
        // (10 / 19.5)^(1/7) = 0.909005
        assert!((wind_at_10m(1.0) / MPS_PER_KNOT - 0.909_005).abs() < 1e-6);
        let site = builtin_site("north-atlantic").unwrap();
        // sea state 6: 37.5 kn at 19.5 m, Hs 5 m, Tp 12.4 s
        let ss6 = site.cells[4];
        assert_eq!((ss6.hs_m, ss6.tp_s, ss6.probability), (5.0, 12.4, 18.7));
        assert!((ss6.wind_mps.unwrap() - 17.536_23).abs() < 1e-5);
        // the winds rise with the sea
        assert!(
            site.cells
                .windows(2)
                .all(|w| w[1].wind_mps > w[0].wind_mps && w[1].hs_m > w[0].hs_m)
        );
    }
}
