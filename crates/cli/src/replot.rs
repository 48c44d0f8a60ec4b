//! Pictures after the run: `hefp plot RUN --field p --time 12e-6` draws one output
//! again (any field, any colour map), `hefp animate RUN --field rho` makes an animated
//! GIF (and an MP4 when `ffmpeg` is on the PATH) from the run's pictures of a field.

use anyhow::{anyhow, bail, Context, Result};
use hefp_output::{animate, picture, Field, FieldData, Frame};
use std::path::{Path, PathBuf};
use vtkio::model::{Attribute, DataSet, Piece};

/// (time, file) of every output listed in `RUN/output.pvd`.
pub fn series(dir: &Path) -> Result<Vec<(f64, PathBuf)>> {
    let pvd = dir.join("output.pvd");
    let text = std::fs::read_to_string(&pvd)
        .with_context(|| format!("{} is not a run directory (no output.pvd)", dir.display()))?;
    let attr = |line: &str, key: &str| -> Option<String> {
        let start = line.find(&format!("{key}=\""))? + key.len() + 2;
        Some(line[start..].split('"').next()?.to_string())
    };
    let mut out = Vec::new();
    for line in text.lines().filter(|l| l.contains("<DataSet")) {
        let (Some(t), Some(f)) = (attr(line, "timestep"), attr(line, "file")) else { continue };
        out.push((t.parse().with_context(|| format!("bad time {t} in {}", pvd.display()))?, dir.join(f)));
    }
    if out.is_empty() {
        bail!("{} lists no outputs", pvd.display());
    }
    Ok(out)
}

struct Loaded {
    x: Vec<f64>,
    y: Vec<f64>,
    radius: Vec<f64>,
    fields: Vec<(String, String, Vec<f64>)>,
}

/// A frame from a `.vtp` file, or from the pieces a `.pvtp` file joins (a distributed
/// run's), in the order it lists them.
fn load_vtp(path: &Path) -> Result<Loaded> {
    if path.extension().is_some_and(|e| e == "pvtp") {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let folder = path.parent().unwrap_or(Path::new("."));
        let mut joined: Option<Loaded> = None;
        for source in text.lines().filter_map(|l| l.split("Source=\"").nth(1)?.split('"').next()) {
            let piece = load_piece(&folder.join(source))?;
            match &mut joined {
                None => joined = Some(piece),
                Some(all) => {
                    all.x.extend(piece.x);
                    all.y.extend(piece.y);
                    all.radius.extend(piece.radius);
                    for (field, (_, _, values)) in all.fields.iter_mut().zip(piece.fields) {
                        field.2.extend(values);
                    }
                }
            }
        }
        return joined.ok_or_else(|| anyhow!("{} joins no pieces", path.display()));
    }
    load_piece(path)
}

fn load_piece(path: &Path) -> Result<Loaded> {
    let vtk = vtkio::Vtk::import(path).map_err(|e| anyhow!("reading {}: {e}", path.display()))?;
    let DataSet::PolyData { pieces, .. } = vtk.data else { bail!("{} holds no particles", path.display()) };
    let Some(Piece::Inline(piece)) = pieces.into_iter().next() else {
        bail!("{} holds no inline piece", path.display())
    };
    let pts = piece.points.into_vec::<f64>().ok_or_else(|| anyhow!("{}: points are not Float64", path.display()))?;
    let (x, y) = (pts.iter().step_by(3).copied().collect(), pts.iter().skip(1).step_by(3).copied().collect());
    let mut radius = Vec::new();
    let mut fields = Vec::new();
    for a in piece.data.point {
        let Attribute::DataArray(d) = a else { continue };
        let values = d.data.into_vec::<f64>().unwrap_or_default();
        let (name, unit) = match d.name.split_once(" [") {
            Some((n, u)) => (n.to_string(), u.trim_end_matches(']').to_string()),
            None => (d.name.clone(), String::new()),
        };
        if name == "radius" {
            radius = values;
        } else if values.len() == pts.len() / 3 {
            fields.push((name, unit, values));
        }
    }
    Ok(Loaded { x, y, radius, fields })
}

/// Draws the output nearest to `time` (the last when none is given).
pub fn plot(dir: &Path, field: &str, time: Option<f64>, log: bool, colormap: &str) -> Result<PathBuf> {
    let all = series(dir)?;
    let (t, file) = match time {
        Some(t) => all.iter().min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs())).cloned(),
        None => all.last().cloned(),
    }
    .ok_or_else(|| anyhow!("no output"))?;
    let data = load_vtp(&file)?;
    let known: Vec<&str> = data.fields.iter().map(|f| f.0.as_str()).collect();
    if !known.contains(&field) {
        bail!("field `{field}` is not in {}: it holds {}", file.display(), known.join(", "));
    }
    let manifest = std::fs::read_to_string(dir.join("scenario.toml")).unwrap_or_default();
    let axisymmetric = manifest.lines().any(|l| l.trim_start().starts_with("geometry") && l.contains("axisymmetric"));
    let frame = Frame {
        time: t,
        axisymmetric,
        x: &data.x,
        y: &data.y,
        radius: &data.radius,
        fields: data.fields.iter().map(|(n, u, v)| Field { name: n, unit: u, data: FieldData::Scalar(v) }).collect(),
    };
    let mut opts = picture::PictureOptions::new(field);
    opts.log_scale = log;
    opts.colormap = colormap.parse().map_err(|e| anyhow!("{e}"))?;
    opts.title = dir.file_name().map_or("hefp".into(), |n| n.to_string_lossy().into_owned());
    let out = dir.join("pictures").join(format!("{field}_t{t:.6e}.png"));
    picture::render_png(&out, &frame, &opts).map_err(|e| anyhow!("{e}"))?;
    Ok(out)
}

/// An animated GIF of the run's pictures of `field` (and an MP4 with ffmpeg).
pub fn animate(dir: &Path, field: &str) -> Result<Vec<PathBuf>> {
    let pics = dir.join("pictures");
    let mut frames: Vec<PathBuf> = std::fs::read_dir(&pics)
        .with_context(|| format!("{} has no pictures/", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name().is_some_and(|n| {
                let n = n.to_string_lossy();
                n.starts_with(&format!("{field}_"))
                    && n[field.len() + 1..].trim_end_matches(".png").chars().all(|c| c.is_ascii_digit())
            })
        })
        .collect();
    frames.sort();
    if frames.is_empty() {
        bail!(
            "no pictures of `{field}` in {}: list it under [output] pictures, or draw frames with `hefp plot`",
            pics.display()
        );
    }
    let gif = dir.join(format!("{field}.gif"));
    animate::gif(&frames, &gif, 400).map_err(|e| anyhow!("{e}"))?;
    let mut made = vec![gif];
    let has_ffmpeg = std::process::Command::new("ffmpeg").arg("-version").output().is_ok_and(|o| o.status.success());
    if has_ffmpeg {
        let mp4 = dir.join(format!("{field}.mp4"));
        let pattern = pics.join(format!("{field}_*.png"));
        let status = std::process::Command::new("ffmpeg")
            .args(["-y", "-loglevel", "error", "-framerate", "3", "-pattern_type", "glob", "-i"])
            .arg(&pattern)
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"])
            .arg(&mp4)
            .status()?;
        if status.success() {
            made.push(mp4);
        }
    }
    Ok(made)
}
