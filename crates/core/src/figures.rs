//! The paper's figures as SVG, drawn with plotters: body angle Y over time (actual, stitched,
//! predicted, the fall threshold, the primitive boundaries and the part where the prediction
//! first passes the threshold; Fig. 2) and the
//! precision–recall curve over inertial multipliers (Fig. 3). Pure: data in, SVG text out.

use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// Fig. 2 for one sequence. Angles are sampled at `sample_rate_hz` from time 0.
pub struct AngleFigure<'a> {
    /// The caption, e.g. the sequence's primitives.
    pub title: &'a str,
    /// Samples per second of every curve.
    pub sample_rate_hz: f64,
    /// The body angle Y measured when the sequence was executed, if it was.
    pub actual: Option<&'a [f64]>,
    /// The stitched trajectory (Algorithm 4).
    pub stitched: &'a [f64],
    /// The predicted trajectory (Algorithm 3).
    pub predicted: &'a [f64],
    /// `fallenThresh` (rad), drawn at ± this value.
    pub fallen_threshold: f64,
    /// Where each part of the sequence starts (s), labelled.
    pub boundaries: &'a [(f64, String)],
    /// The part (an index into `boundaries`) in which the prediction first passes the
    /// threshold; `None` when it stands.
    pub first_unsafe: Option<usize>,
}

/// One point of Fig. 3.
pub struct PrPoint {
    /// The multiplier the point is labelled with.
    pub inertial_multiplier: f64,
    /// Its precision, the vertical axis.
    pub precision: f64,
    /// Its recall, the horizontal axis.
    pub recall: f64,
}

/// A figure, or plotters' error as text.
type Result<T> = std::result::Result<T, String>;

/// Any drawing error as text.
fn fail(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The size of Fig. 2 (px): the chart, then the legend's column to its right.
const ANGLE_SIZE: (u32, u32) = (1000, 460);
/// Width of the legend's column of Fig. 2 (px), outside the data.
const LEGEND_WIDTH: u32 = 190;
/// The shades of the parts of a sequence (single P1, then per later primitive its
/// interpolation and its start_single part): primitives alternate between the first two,
/// interpolations take the third.
const PART_SHADES: [RGBColor; 3] = [
    RGBColor(255, 255, 255),
    RGBColor(230, 236, 246),
    RGBColor(252, 232, 204),
];
/// The colour of the fall thresholds.
const THRESHOLD: RGBColor = RGBColor(170, 0, 0);
/// The outline and name of the part in which the prediction first passes the threshold.
const UNSAFE: RGBColor = RGBColor(214, 40, 40);
/// That part's shade, instead of its own.
const UNSAFE_SHADE: RGBColor = RGBColor(250, 218, 218);

/// One entry of a legend: its label and how its line is drawn.
struct LegendEntry {
    label: String,
    color: RGBColor,
    /// Dash and gap (px); a solid line when the dash is 0.
    dash: (u32, u32),
}

/// Draws a legend in its own area, outside the chart: one line sample and label per entry.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[LegendEntry],
) -> Result<()> {
    let (x, mut y) = (8, 48);
    for entry in entries {
        let sample = [(x, y), (x + 28, y)];
        let style = entry.color.stroke_width(2);
        if entry.dash.0 == 0 {
            area.draw(&PathElement::new(sample, style)).map_err(fail)?;
        } else {
            area.draw(&DashedPathElement::new(
                sample,
                entry.dash.0,
                entry.dash.1,
                style,
            ))
            .map_err(fail)?;
        }
        area.draw(&Text::new(
            entry.label.clone(),
            (x + 36, y - 7),
            ("sans-serif", 14),
        ))
        .map_err(fail)?;
        y += 24;
    }
    Ok(())
}

/// Draws Fig. 2: the three curves (actual dash-dot black, stitched dashed blue, predicted red,
/// as in the paper), the fall thresholds ±`fallenThresh` (Algorithm 3 compares |angle|) as
/// dashed lines, and each part of the sequence as a shaded band labelled with its primitive
/// (or `A-B` for the interpolation between two), the first unsafe part in red, outlined and
/// named; the legend stands beside the chart, so it covers no data.
pub fn angle_figure(figure: &AngleFigure<'_>) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, ANGLE_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        let (plot, legend) = root.split_horizontally(ANGLE_SIZE.0 - LEGEND_WIDTH);
        let time = |n: usize| n.saturating_sub(1) as f64 / figure.sample_rate_hz;
        let length = figure
            .stitched
            .len()
            .max(figure.actual.map_or(0, <[f64]>::len));
        let end = time(length).max(0.01);
        let all = figure
            .stitched
            .iter()
            .chain(figure.predicted)
            .chain(figure.actual.into_iter().flatten());
        let peak = all
            .fold(figure.fallen_threshold, |m, v| m.max(v.abs()))
            .min(4.0 * figure.fallen_threshold)
            * 1.25;
        let mut chart = ChartBuilder::on(&plot)
            .caption(figure.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(52)
            .build_cartesian_2d(0.0..end, -peak..peak)
            .map_err(fail)?;
        // The parts first, so that the grid and the curves are drawn over them.
        let parts: Vec<(f64, f64, &str)> = figure
            .boundaries
            .iter()
            .enumerate()
            .map(|(i, (start, label))| {
                let next = figure.boundaries.get(i + 1).map_or(end, |(s, _)| *s);
                (start.min(end), next.min(end), label.as_str())
            })
            .collect();
        chart
            .draw_series(parts.iter().enumerate().map(|(i, &(from, to, _))| {
                let shade = if figure.first_unsafe == Some(i) {
                    UNSAFE_SHADE
                } else {
                    PART_SHADES[if i % 2 == 1 { 2 } else { i / 2 % 2 }]
                };
                Rectangle::new([(from, -peak), (to, peak)], shade.filled())
            }))
            .map_err(fail)?;
        let unsafe_part = figure.first_unsafe.and_then(|i| parts.get(i));
        if let Some(&(from, to, _)) = unsafe_part {
            chart
                .draw_series([Rectangle::new(
                    [(from, -peak), (to, peak)],
                    UNSAFE.stroke_width(2),
                )])
                .map_err(fail)?;
        }
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc("body angle Y (rad)")
            .light_line_style(BLACK.mix(0.05))
            .draw()
            .map_err(fail)?;
        for sign in [1.0, -1.0] {
            let y = sign * figure.fallen_threshold;
            chart
                .draw_series(DashedLineSeries::new(
                    [(0.0, y), (end, y)],
                    10,
                    5,
                    THRESHOLD.stroke_width(1),
                ))
                .map_err(fail)?;
        }
        let points = |samples: &[f64]| -> Vec<(f64, f64)> {
            samples
                .iter()
                .enumerate()
                .map(|(i, &v)| (i as f64 / figure.sample_rate_hz, v.clamp(-peak, peak)))
                .collect()
        };
        let mut entries = Vec::new();
        if let Some(actual) = figure.actual {
            chart
                .draw_series(DashedLineSeries::new(
                    points(actual),
                    6,
                    3,
                    BLACK.stroke_width(2),
                ))
                .map_err(fail)?;
            entries.push(LegendEntry {
                label: "actual".into(),
                color: BLACK,
                dash: (6, 3),
            });
        }
        chart
            .draw_series(DashedLineSeries::new(
                points(figure.stitched),
                8,
                4,
                BLUE.stroke_width(2),
            ))
            .map_err(fail)?;
        chart
            .draw_series(LineSeries::new(
                points(figure.predicted),
                RED.stroke_width(2),
            ))
            .map_err(fail)?;
        entries.extend([
            LegendEntry {
                label: "stitched".into(),
                color: BLUE,
                dash: (8, 4),
            },
            LegendEntry {
                label: "predicted".into(),
                color: RED,
                dash: (0, 0),
            },
            LegendEntry {
                label: format!("fall threshold ±{} rad", figure.fallen_threshold),
                color: THRESHOLD,
                dash: (10, 5),
            },
        ]);
        // Each part's name at the top of its band; interpolations one row lower, so that a
        // short interpolation's name does not run into its neighbours'.
        let row = 0.07 * peak;
        chart
            .draw_series(parts.iter().enumerate().map(|(i, &(from, _, label))| {
                Text::new(
                    label.to_string(),
                    (from + 0.004 * end, peak - row * (0.3 + (i % 2) as f64)),
                    ("sans-serif", 12),
                )
            }))
            .map_err(fail)?;
        // At the bottom of its band, clear of the part names at the top.
        if let Some(&(from, _, label)) = unsafe_part {
            chart
                .draw_series([Text::new(
                    format!("first unsafe: {label}"),
                    (from + 0.004 * end, -peak + row * 1.4),
                    ("sans-serif", 13).into_font().color(&UNSAFE),
                )])
                .map_err(fail)?;
        }
        draw_legend(&legend, &entries)?;
        root.present().map_err(fail)?;
    }
    Ok(svg)
}

/// Size of Fig. 3 (px).
const PR_SIZE: (u32, u32) = (640, 520);
/// Font size of Fig. 3's point labels (px).
const PR_LABEL_PX: u32 = 13;
/// The width of one character of a point label as laid out (px): an estimate, since the SVG's
/// reader chooses the font.
const PR_CHAR_PX: i32 = 8;
/// The colour of the recommended multiplier.
const RECOMMENDED: RGBColor = RGBColor(200, 0, 0);
/// Points that fall on the same place, within this in recall and in precision, share one
/// label: a sweep often gives several multipliers the same precision and recall.
const SAME_PLACE: f64 = 0.005;

/// A multiplier with its index in the sweep.
type SweptMultiplier = (usize, f64);

/// The multipliers of one place, as one label: runs of consecutive sweep points as `a–b`.
fn multipliers_label(multipliers: &[SweptMultiplier]) -> String {
    let mut runs: Vec<Vec<f64>> = Vec::new();
    let mut previous: Option<usize> = None;
    for &(index, multiplier) in multipliers {
        match runs.last_mut() {
            Some(run) if previous == Some(index.wrapping_sub(1)) => run.push(multiplier),
            _ => runs.push(vec![multiplier]),
        }
        previous = Some(index);
    }
    runs.iter()
        .map(|run| match run.as_slice() {
            [first, .., last] => format!("{first}–{last}"),
            [only] => format!("{only}"),
            [] => unreachable!("a run has a multiplier"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// A label's box (px): left, top, right, bottom.
type LabelBox = (i32, i32, i32, i32);

fn overlaps(a: &LabelBox, b: &LabelBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// Where the label of each point goes (its top-left corner, px): the first of six places
/// around the point, then of two wider rings, that stays inside `bounds` and overlaps no
/// point and no label placed before; if none does, the last place of the widest ring.
fn place_labels(points: &[(i32, i32)], widths: &[i32], bounds: LabelBox) -> Vec<(i32, i32)> {
    let height = PR_LABEL_PX as i32 + 2;
    let dots: Vec<LabelBox> = points
        .iter()
        // Room for the recommended point's ring too.
        .map(|&(x, y)| (x - 10, y - 10, x + 10, y + 10))
        .collect();
    let mut placed: Vec<LabelBox> = Vec::new();
    for (&(x, y), &width) in points.iter().zip(widths) {
        let candidates: Vec<(i32, i32)> = [1, 2, 4]
            .into_iter()
            .flat_map(|ring| {
                let d = 7 * ring;
                [
                    (x + d, y - height / 2),
                    (x - d - width, y - height / 2),
                    (x + d / 2, y - d - height),
                    (x + d / 2, y + d),
                    (x - width - d / 2, y - d - height),
                    (x - width - d / 2, y + d),
                ]
            })
            .collect();
        let boxed = |(left, top): (i32, i32)| (left, top, left + width, top + height);
        let fits = |b: &LabelBox| {
            b.0 >= bounds.0
                && b.1 >= bounds.1
                && b.2 <= bounds.2
                && b.3 <= bounds.3
                && !placed.iter().chain(&dots).any(|other| overlaps(b, other))
        };
        let chosen = candidates
            .iter()
            .map(|&corner| boxed(corner))
            .find(fits)
            .unwrap_or_else(|| boxed(*candidates.last().expect("candidates")));
        placed.push(chosen);
    }
    placed.iter().map(|b| (b.0, b.1)).collect()
}

/// Draws Fig. 3: precision against recall, each point labelled with its multiplier (points at
/// the same place share a label; labels are placed so that none covers another or a point),
/// and the recommended multiplier, if any, ringed and named in the corner.
pub fn precision_recall_figure(
    title: &str,
    points: &[PrPoint],
    recommended: Option<f64>,
) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, PR_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(16)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..1.05, 0.0..1.05)
            .map_err(fail)?;
        chart
            .configure_mesh()
            .x_desc("recall")
            .y_desc("precision")
            .draw()
            .map_err(fail)?;
        let xy: Vec<(f64, f64)> = points.iter().map(|p| (p.recall, p.precision)).collect();
        chart
            .draw_series(LineSeries::new(xy.clone(), BLUE.stroke_width(2)))
            .map_err(fail)?;
        chart
            .draw_series(xy.iter().map(|&p| Circle::new(p, 4, BLUE.filled())))
            .map_err(fail)?;
        // One label per place, listing its multipliers in sweep order.
        let mut places: Vec<((f64, f64), Vec<SweptMultiplier>)> = Vec::new();
        for (i, &at) in xy.iter().enumerate() {
            let multiplier = (i, points[i].inertial_multiplier);
            let same = |q: &(f64, f64)| {
                (q.0 - at.0).abs() <= SAME_PLACE && (q.1 - at.1).abs() <= SAME_PLACE
            };
            match places.iter_mut().find(|(q, _)| same(q)) {
                Some((_, multipliers)) => multipliers.push(multiplier),
                None => places.push((at, vec![multiplier])),
            }
        }
        let labels: Vec<String> = places
            .iter()
            .map(|(_, multipliers)| multipliers_label(multipliers))
            .collect();
        let pixels: Vec<(i32, i32)> = places
            .iter()
            .map(|(at, _)| chart.backend_coord(at))
            .collect();
        let widths: Vec<i32> = labels
            .iter()
            .map(|l| PR_CHAR_PX * l.chars().count() as i32)
            .collect();
        let (x_range, y_range) = chart.plotting_area().get_pixel_range();
        let bounds = (x_range.start, y_range.start, x_range.end, y_range.end);
        for (label, corner) in labels.iter().zip(place_labels(&pixels, &widths, bounds)) {
            root.draw(&Text::new(
                label.clone(),
                corner,
                ("sans-serif", PR_LABEL_PX),
            ))
            .map_err(fail)?;
        }
        if let Some(multiplier) = recommended {
            if let Some(at) = points
                .iter()
                .find(|p| p.inertial_multiplier == multiplier)
                .map(|p| (p.recall, p.precision))
            {
                chart
                    .draw_series([Circle::new(at, 9, RECOMMENDED.stroke_width(2))])
                    .map_err(fail)?;
            }
            root.draw(&Text::new(
                format!("recommended inertialMultiplier: {multiplier}"),
                (x_range.start + 8, y_range.end - 22),
                ("sans-serif", 14).into_font().color(&RECOMMENDED),
            ))
            .map_err(fail)?;
        }
        root.present().map_err(fail)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// The texts of a well-formed SVG document, and how many polylines it draws.
    fn parse(svg: &str) -> (Vec<String>, usize) {
        let document = roxmltree::Document::parse(svg).expect("the SVG is well-formed XML");
        assert_eq!(document.root_element().tag_name().name(), "svg");
        let texts = document
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        let polylines = document
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .count();
        (texts, polylines)
    }

    #[test]
    fn the_angle_figure_draws_its_curves() {
        let stitched = [0.0, 0.1, 0.2, 0.3];
        let predicted = [0.0, 0.1, 0.3, 1.2];
        let figure = |actual| AngleFigure {
            title: "A, B",
            sample_rate_hz: 100.0,
            actual,
            stitched: &stitched,
            predicted: &predicted,
            fallen_threshold: 1.0,
            boundaries: &[],
            first_unsafe: None,
        };
        let (texts, with_actual) =
            parse(&angle_figure(&figure(Some(&[0.0, 0.1, 0.25, 1.1]))).unwrap());
        for label in ["actual", "stitched", "predicted", "A, B"] {
            assert!(texts.iter().any(|t| t == label), "{label} in {texts:?}");
        }
        let (texts, without_actual) = parse(&angle_figure(&figure(None)).unwrap());
        assert!(!texts.iter().any(|t| t == "actual"));
        assert!(
            with_actual > without_actual,
            "the actual curve is drawn only when there is one"
        );
    }

    #[test]
    fn the_pr_figure_labels_every_point() {
        let points: Vec<PrPoint> = [(60.0, 1.0, 0.4), (90.0, 0.72, 1.0)]
            .map(|(m, p, r)| PrPoint {
                inertial_multiplier: m,
                precision: p,
                recall: r,
            })
            .into();
        let (texts, _) = parse(&precision_recall_figure("PR", &points, None).unwrap());
        assert!(
            texts.iter().any(|t| t == "60") && texts.iter().any(|t| t == "90"),
            "{texts:?}"
        );
    }

    /// The SVG's elements of one tag, each as its attributes and its text.
    fn elements(svg: &str, tag: &str) -> Vec<(HashMap<String, String>, String)> {
        let document = roxmltree::Document::parse(svg).expect("the SVG is well-formed XML");
        document
            .descendants()
            .filter(|n| n.has_tag_name(tag))
            .map(|n| {
                let attributes = n
                    .attributes()
                    .map(|a| (a.name().to_string(), a.value().to_string()))
                    .collect();
                (attributes, n.text().unwrap_or("").trim().to_string())
            })
            .collect()
    }

    fn number(attributes: &HashMap<String, String>, name: &str) -> f64 {
        attributes[name].parse().expect("a number")
    }

    /// The (x, y) points of a polyline.
    fn polyline_points(attributes: &HashMap<String, String>) -> Vec<(f64, f64)> {
        attributes["points"]
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').expect("x,y");
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect()
    }

    fn hex(color: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", color.0, color.1, color.2)
    }

    /// Fig. 2 of two primitives of 1 s with the 0.2 s interpolation between them, at 100 Hz,
    /// predicted past the threshold of 0.5 rad; and its parts.
    fn wave_then_bow(first_unsafe: Option<usize>) -> (String, [(f64, String); 3]) {
        let stitched: Vec<f64> = (0..221).map(|i| 0.002 * i as f64).collect();
        let predicted: Vec<f64> = stitched.iter().map(|v| 3.0 * v).collect();
        let boundaries = [
            (0.0, "Wave".to_string()),
            (1.0, "Wave-Bow".to_string()),
            (1.2, "Bow".to_string()),
        ];
        let svg = angle_figure(&AngleFigure {
            title: "Wave, Bow",
            sample_rate_hz: 100.0,
            actual: None,
            stitched: &stitched,
            predicted: &predicted,
            fallen_threshold: 0.5,
            boundaries: &boundaries,
            first_unsafe,
        })
        .unwrap();
        (svg, boundaries)
    }

    #[test]
    fn the_angle_figure_shades_and_names_each_part_draws_both_thresholds_and_keeps_its_legend_off_the_data()
     {
        let (svg, boundaries) = wave_then_bow(None);

        // A band per part, left to right, touching, interpolations in their own shade.
        let bands: Vec<_> = elements(&svg, "rect")
            .into_iter()
            .map(|(a, _)| a)
            .filter(|a| number(a, "x") > 0.0)
            .collect();
        assert_eq!(bands.len(), boundaries.len(), "{bands:?}");
        for pair in bands.windows(2) {
            let end = number(&pair[0], "x") + number(&pair[0], "width");
            assert!((end - number(&pair[1], "x")).abs() <= 1.0, "{pair:?}");
        }
        assert_eq!(bands[1]["fill"], hex(PART_SHADES[2]));
        assert_ne!(bands[0]["fill"], bands[1]["fill"]);
        assert_ne!(bands[2]["fill"], bands[1]["fill"]);
        let plot_right = number(&bands[2], "x") + number(&bands[2], "width");
        let (top, bottom) = (
            number(&bands[0], "y"),
            number(&bands[0], "y") + number(&bands[0], "height"),
        );

        // Each part's name once, inside its band.
        let texts = elements(&svg, "text");
        for ((_, label), band) in boundaries.iter().zip(&bands) {
            let named: Vec<_> = texts.iter().filter(|(_, t)| t == label).collect();
            assert_eq!(named.len(), 1, "{label}: {named:?}");
            let x = number(&named[0].0, "x");
            let left = number(band, "x");
            assert!(
                left <= x && x < left + number(band, "width"),
                "{label} at {x}"
            );
        }

        // The thresholds: dashed lines across the data at two heights, symmetric about 0.
        let threshold_heights: std::collections::BTreeSet<i64> = elements(&svg, "polyline")
            .iter()
            .filter(|(a, _)| a["stroke"] == hex(THRESHOLD))
            .flat_map(|(a, _)| polyline_points(a))
            .filter(|&(x, _)| x <= plot_right)
            .map(|(_, y)| y as i64)
            .collect();
        assert_eq!(threshold_heights.len(), 2, "{threshold_heights:?}");
        let (upper, lower) = (
            *threshold_heights.first().unwrap() as f64,
            *threshold_heights.last().unwrap() as f64,
        );
        assert!(
            ((upper + lower) / 2.0 - (top + bottom) / 2.0).abs() <= 1.0,
            "{upper} {lower}"
        );
        assert!(upper > top && lower < bottom);

        // The legend names the curves and the threshold, right of every point of the data.
        let data_right = elements(&svg, "polyline")
            .iter()
            .filter(|(a, _)| a["stroke"] == hex(BLUE) || a["stroke"] == hex(RED))
            .flat_map(|(a, _)| polyline_points(a))
            .map(|(x, _)| x)
            .filter(|&x| x <= plot_right)
            .fold(0.0, f64::max);
        for label in ["stitched", "predicted", "fall threshold ±0.5 rad"] {
            let (attributes, _) = texts
                .iter()
                .find(|(_, t)| t == label)
                .unwrap_or_else(|| panic!("{label} in the legend"));
            assert!(
                number(attributes, "x") > plot_right.max(data_right),
                "{label}"
            );
        }
    }

    #[test]
    fn the_angle_figure_outlines_and_names_the_first_unsafe_part_exactly_when_given() {
        let outlines = |svg: &str| -> Vec<HashMap<String, String>> {
            elements(svg, "rect")
                .into_iter()
                .map(|(a, _)| a)
                .filter(|a| a.get("stroke") == Some(&hex(UNSAFE)))
                .collect()
        };
        let marks = |svg: &str| -> Vec<String> {
            elements(svg, "text")
                .into_iter()
                .map(|(_, t)| t)
                .filter(|t| t.starts_with("first unsafe"))
                .collect()
        };

        let (standing, _) = wave_then_bow(None);
        assert!(outlines(&standing).is_empty() && marks(&standing).is_empty());

        let (falling, _) = wave_then_bow(Some(1));
        assert_eq!(marks(&falling), ["first unsafe: Wave-Bow"]);
        let outline = outlines(&falling);
        assert_eq!(outline.len(), 1, "{outline:?}");
        // The interpolation's band, in red instead of its own shade, outlined.
        let bands = |svg: &str| -> Vec<HashMap<String, String>> {
            elements(svg, "rect")
                .into_iter()
                .map(|(a, _)| a)
                .filter(|a| number(a, "x") > 0.0 && a["fill"] != "none")
                .collect()
        };
        let shades = |svg: &str| -> Vec<String> {
            bands(svg).into_iter().map(|a| a["fill"].clone()).collect()
        };
        let mut expected = shades(&standing);
        expected[1] = hex(UNSAFE_SHADE);
        assert_eq!(shades(&falling), expected);
        let band = &bands(&falling)[1];
        for edge in ["x", "width"] {
            assert!(
                (number(&outline[0], edge) - number(band, edge)).abs() <= 1.0,
                "{edge}: {outline:?} vs {band:?}"
            );
        }
    }

    #[test]
    fn the_pr_figure_labels_do_not_overlap_and_the_recommendation_is_marked() {
        // Crowded: pairs a hundredth apart, and two multipliers at one place.
        let points: Vec<PrPoint> = [
            (10.0, 1.0, 0.2),
            (20.0, 1.0, 0.2),
            (30.0, 0.99, 0.21),
            (40.0, 0.98, 0.22),
            (50.0, 0.97, 0.23),
            (60.0, 0.8, 0.9),
            (70.0, 0.79, 0.91),
            (80.0, 0.78, 1.0),
            (90.0, 0.77, 1.0),
        ]
        .map(|(m, p, r)| PrPoint {
            inertial_multiplier: m,
            precision: p,
            recall: r,
        })
        .into();
        let svg = precision_recall_figure("PR", &points, Some(80.0)).unwrap();
        let texts = elements(&svg, "text");
        let labels: Vec<_> = texts
            .iter()
            .filter(|(_, t)| t.chars().next().is_some_and(|c| c.is_ascii_digit()))
            .filter(|(_, t)| !t.contains('.'))
            .collect();
        let names: Vec<&str> = labels.iter().map(|(_, t)| t.as_str()).collect();
        for name in ["10–20", "30", "40", "50", "60", "70", "80", "90"] {
            assert_eq!(
                names.iter().filter(|n| **n == name).count(),
                1,
                "{name} in {names:?}"
            );
        }
        let boxes: Vec<LabelBox> = labels
            .iter()
            .map(|(a, t)| {
                let (x, y) = (number(a, "x") as i32, number(a, "y") as i32);
                let width = PR_CHAR_PX * t.chars().count() as i32;
                (x, y, x + width, y + PR_LABEL_PX as i32)
            })
            .collect();
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                assert!(!overlaps(a, b), "{a:?} and {b:?} of {names:?}");
            }
        }
        assert!(
            texts
                .iter()
                .any(|(_, t)| t == "recommended inertialMultiplier: 80"),
            "{texts:?}"
        );
        let rings: Vec<_> = elements(&svg, "circle")
            .into_iter()
            .filter(|(a, _)| a["stroke"] == hex(RECOMMENDED))
            .collect();
        assert_eq!(rings.len(), 1);
        let eighty = elements(&svg, "circle")
            .into_iter()
            .filter(|(a, _)| a["fill"] == hex(BLUE))
            .nth(7)
            .expect("the eighth point");
        for axis in ["cx", "cy"] {
            assert_eq!(rings[0].0[axis], eighty.0[axis]);
        }
        let unmarked = precision_recall_figure("PR", &points, None).unwrap();
        assert!(!unmarked.contains("recommended"));
    }

    #[test]
    fn runs_of_multipliers_at_one_place_share_a_label() {
        assert_eq!(multipliers_label(&[(0, 10.0)]), "10");
        assert_eq!(
            multipliers_label(&[(0, 10.0), (1, 20.0), (2, 30.0)]),
            "10–30"
        );
        assert_eq!(
            multipliers_label(&[(0, 10.0), (1, 20.0), (4, 50.0)]),
            "10–20, 50"
        );
    }
}
