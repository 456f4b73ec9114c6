//! Traction fields: the outline of the adhesion (stick) region, a coarser
//! copy of a large field for drawing, and the traction map of FASTSIM.

use super::map::{self, Aspect, Cell, Map, Overlay};
use super::svg::{Rgb, BLACK};
use anyhow::Result;
use wheelrail_contact::creep::{CellState, TractionCell, TractionField, TractionStrip};

/// The merged x-intervals of the stick cells of one strip.
fn stick_intervals(strip: &TractionStrip) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for c in &strip.cells {
        if c.state != CellState::Stick {
            continue;
        }
        let (lo, hi) = (c.x - 0.5 * strip.dx, c.x + 0.5 * strip.dx);
        match out.last_mut() {
            Some(last) if (last.0 - hi).abs() <= 1e-9 * strip.dx || (last.1 - lo).abs() <= 1e-9 * strip.dx => {
                last.0 = last.0.min(lo);
                last.1 = last.1.max(hi);
            }
            _ => out.push((lo, hi)),
        }
    }
    out
}

/// The parts of the line where exactly one of the two interval sets covers it.
fn symmetric_difference(a: &[(f64, f64)], b: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut cuts: Vec<f64> = a.iter().chain(b).flat_map(|&(l, h)| [l, h]).collect();
    cuts.sort_by(f64::total_cmp);
    let inside = |set: &[(f64, f64)], x: f64| set.iter().any(|&(l, h)| l <= x && x <= h);
    cuts.windows(2)
        .filter(|w| w[1] > w[0])
        .filter(|w| {
            let m = 0.5 * (w[0] + w[1]);
            inside(a, m) != inside(b, m)
        })
        .map(|w| (w[0], w[1]))
        .collect()
}

/// The outline of the adhesion (stick) region of a traction field, as
/// segments [(x0, y0), (x1, y1)] \[m\].
pub fn stick_outline(field: &TractionField) -> Vec<[(f64, f64); 2]> {
    let mut segs = Vec::new();
    let intervals: Vec<Vec<(f64, f64)>> = field.strips.iter().map(stick_intervals).collect();
    for (s, iv) in field.strips.iter().zip(&intervals) {
        let (y0, y1) = (s.y - 0.5 * s.dy, s.y + 0.5 * s.dy);
        for &(lo, hi) in iv {
            segs.push([(lo, y0), (lo, y1)]);
            segs.push([(hi, y0), (hi, y1)]);
        }
    }
    let empty = Vec::new();
    for j in 0..=field.strips.len() {
        let below = if j > 0 { &intervals[j - 1] } else { &empty };
        let above = intervals.get(j).unwrap_or(&empty);
        let y = if j < field.strips.len() {
            field.strips[j].y - 0.5 * field.strips[j].dy
        } else {
            let s = &field.strips[j - 1];
            s.y + 0.5 * s.dy
        };
        for (l, h) in symmetric_difference(below, above) {
            segs.push([(l, y), (h, y)]);
        }
    }
    segs
}

/// The most strips, and cells per strip, a traction map draws.
pub const MAP_MAX_CELLS: usize = 200;

/// A coarser copy of a field for drawing, when it has more than `max`
/// strips or cells per strip: groups of neighbouring strips become one
/// (the middle strip's cells, the group's width), groups of neighbouring
/// cells one cell (mean traction and pressure; stick if at least half
/// stick). `None` when the field is small enough.
fn reduce_field(field: &TractionField, max: usize) -> Option<TractionField> {
    let ny = field.strips.len();
    let nx = field.strips.iter().map(|s| s.cells.len()).max().unwrap_or(0);
    if ny <= max && nx <= max {
        return None;
    }
    let (ky, kx) = (ny.div_ceil(max), nx.div_ceil(max));
    let strips = field
        .strips
        .chunks(ky)
        .map(|group| {
            let mid = &group[group.len() / 2];
            let dy: f64 = group.iter().map(|s| s.dy).sum();
            let y = group.iter().map(|s| s.y * s.dy).sum::<f64>() / dy;
            // re-bin the strip into equal cells of about kx original cells:
            // each original cell goes to the bin its centre falls in
            let n_bins = mid.cells.len().div_ceil(kx);
            let dx = mid.dx * mid.cells.len() as f64 / n_bins as f64;
            let mut bins = vec![(0.0, 0.0, 0.0, 0usize, 0usize); n_bins]; // Σp, Στx, Στy, stick, count
            for c in &mid.cells {
                let k = (((mid.x_lead - c.x) / dx) as usize).min(n_bins - 1);
                let b = &mut bins[k];
                b.0 += c.pressure;
                b.1 += c.tx;
                b.2 += c.ty;
                b.3 += usize::from(c.state == CellState::Stick);
                b.4 += 1;
            }
            let cells = bins
                .iter()
                .enumerate()
                .filter(|(_, b)| b.4 > 0)
                .map(|(k, &(p, tx, ty, stick, n))| {
                    let n_f = n as f64;
                    TractionCell {
                        x: mid.x_lead - (k as f64 + 0.5) * dx,
                        pressure: p / n_f,
                        tx: tx / n_f,
                        ty: ty / n_f,
                        state: if 2 * stick >= n {
                            CellState::Stick
                        } else {
                            CellState::Slip
                        },
                    }
                })
                .collect();
            TractionStrip {
                y,
                dy,
                x_lead: mid.x_lead,
                dx,
                cells,
            }
        })
        .collect();
    Some(TractionField { strips })
}

/// The grey of a contact outline (the ellipse or the elements in contact).
pub const OUTLINE_GREY: Rgb = Rgb(150, 150, 150);

/// A heat map of the tangential traction |τ| over the contact ellipse
/// (grey) with the adhesion region outlined (black), x (rolling
/// direction) to the right, at equal scales.
pub fn traction_map_svg(field: &TractionField, a: f64, b: f64, title: &str) -> Result<String> {
    // the caption's numbers come from the full field, the picture maybe from a reduced one
    let tmax = field
        .strips
        .iter()
        .flat_map(|s| s.cells.iter().map(|c| c.tx.hypot(c.ty)))
        .fold(0.0_f64, f64::max);
    let (stick, total) = field.stick_and_total_area();
    let reduced = reduce_field(field, MAP_MAX_CELLS);
    let drawn_at_full = reduced.is_none();
    let field = reduced.as_ref().unwrap_or(field);
    let mm = 1e3;
    let cells = field
        .strips
        .iter()
        .flat_map(|s| {
            s.cells.iter().map(move |c| Cell {
                x0: (c.x - 0.5 * s.dx) * mm,
                x1: (c.x + 0.5 * s.dx) * mm,
                y0: (s.y - 0.5 * s.dy) * mm,
                y1: (s.y + 0.5 * s.dy) * mm,
                value: c.tx.hypot(c.ty) / 1e6,
            })
        })
        .collect::<Vec<_>>();
    let vmax = cells.iter().map(|c| c.value).fold(0.0_f64, f64::max);
    let scaled = |segs: Vec<[(f64, f64); 2]>| -> Vec<[(f64, f64); 2]> {
        segs.into_iter()
            .map(|[p, q]| [(p.0 * mm, p.1 * mm), (q.0 * mm, q.1 * mm)])
            .collect()
    };
    let subtitle = format!(
        "colour: |τ| (max {:.1} MPa); black outline: adhesion region ({:.0} % of the area); grey: the contact ellipse; leading edge at x = +a{}",
        tmax / 1e6,
        100.0 * stick / total.max(f64::MIN_POSITIVE),
        if drawn_at_full { "" } else { "; drawn at reduced resolution (the CSV has every cell)" }
    );
    Ok(map::svg(&Map {
        title: title.to_string(),
        subtitle,
        x_label: "x [mm] (rolling direction)".into(),
        y_label: "y [mm] (lateral)".into(),
        unit: "|τ| [MPa]".into(),
        x_range: (-1.05 * a * mm, 1.05 * a * mm),
        y_range: (-1.05 * b * mm, 1.05 * b * mm),
        cells,
        vmax,
        overlays: vec![
            Overlay {
                segments: map::ellipse(a * mm, b * mm),
                colour: OUTLINE_GREY,
                width: 2.0,
            },
            Overlay {
                segments: scaled(stick_outline(field)),
                colour: BLACK,
                width: 2.0,
            },
        ],
        aspect: Aspect::Equal { max_height: 620.0 },
        width: 900.0,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strip(y: f64, states: &[CellState]) -> TractionStrip {
        // cells of length 1 from x_lead = n/2 downwards
        let n = states.len() as f64;
        TractionStrip {
            y,
            dy: 1.0,
            x_lead: 0.5 * n,
            dx: 1.0,
            cells: states
                .iter()
                .enumerate()
                .map(|(i, &state)| TractionCell {
                    x: 0.5 * n - (i as f64 + 0.5),
                    pressure: 1.0,
                    tx: 0.0,
                    ty: 0.0,
                    state,
                })
                .collect(),
        }
    }

    #[test]
    fn stick_outline_is_the_boundary_of_the_stick_cells() {
        use CellState::{Slip, Stick};
        // two strips of four cells (x from +2 to −2), y = 0 and 1:
        // strip 0: stick on [0, 2], strip 1: stick on [1, 2]
        let field = TractionField {
            strips: vec![
                strip(0.0, &[Stick, Stick, Slip, Slip]),
                strip(1.0, &[Stick, Slip, Slip, Slip]),
            ],
        };
        let mut segs: Vec<[(f64, f64); 2]> = stick_outline(&field);
        let total: f64 = segs.iter().map(|[p, q]| (q.0 - p.0).hypot(q.1 - p.1)).sum();
        // perimeter of the union of [0,2]×[−½,½] and [1,2]×[½,1½]: 2 + 1 + 1 + 1 + 1 + 2 = 8
        assert!((total - 8.0).abs() < 1e-12, "{segs:?}");
        // the step at y = ½ between x = 0 and 1 is on the outline
        segs.retain(|[p, q]| (p.1 - 0.5).abs() < 1e-12 && (q.1 - 0.5).abs() < 1e-12);
        assert_eq!(segs, vec![[(0.0, 0.5), (1.0, 0.5)]]);
        // no stick cell: no outline
        let slip = TractionField {
            strips: vec![strip(0.0, &[Slip, Slip])],
        };
        assert!(stick_outline(&slip).is_empty());
    }

    #[test]
    fn large_fields_are_drawn_reduced() {
        use CellState::Stick;
        // 431 cells (kx = 3 leaves a remainder), 450 strips (ky = 3)
        let big = TractionField {
            strips: (0..450).map(|j| strip(j as f64, &[Stick; 431])).collect(),
        };
        let r = reduce_field(&big, 200).unwrap();
        assert_eq!(r.strips.len(), 150);
        assert!(r.strips.iter().all(|s| s.cells.len() == 144));
        // the area drawn is the field's area, and the cells span the strip exactly
        let area = |f: &TractionField| f.strips.iter().map(|s| s.dy * s.dx * s.cells.len() as f64).sum::<f64>();
        assert!((area(&r) / area(&big) - 1.0).abs() < 1e-12);
        for s in &r.strips {
            let last = s.cells.last().unwrap();
            assert!((last.x - 0.5 * s.dx - (s.x_lead - 431.0)).abs() < 1e-9, "trailing edge");
        }
        assert!(reduce_field(&r, 200).is_none());
    }
}
