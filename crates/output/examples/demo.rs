//! Renders sample pictures, a line plot, a GIF and VTK files of synthetic
//! frames, for looking at the output by eye:
//!
//! ```text
//! cargo run -p hefp-output --example demo -- /tmp/hefp_output_demo
//! ```

use std::path::{Path, PathBuf};

use hefp_output::lineplot::{render_lines, Series, SeriesStyle};
use hefp_output::picture::{render_png, Colormap, PictureOptions};
use hefp_output::{animate, vtk, Field, Frame};

/// Particles on a square lattice of spacing `h` filling a disk of radius `a`
/// centred at `(cx, cy)`, keeping only `x ≥ 0` when `half` is set.
fn disk(a: f64, h: f64, cx: f64, cy: f64, half: bool) -> (Vec<f64>, Vec<f64>) {
    let n = (a / h).ceil() as i64;
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for i in -n..=n {
        for j in -n..=n {
            let (px, py) = ((i as f64 + 0.5) * h, (j as f64 + 0.5) * h);
            if px * px + py * py <= a * a && (!half || px > 0.0) {
                x.push(cx + px);
                y.push(cy + py);
            }
        }
    }
    (x, y)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "/tmp/hefp_output_demo".into()));
    std::fs::create_dir_all(&dir)?;

    // Planar: a 20 mm radius disk with a radial density, plus a 6 mm plate.
    let a = 0.02;
    let h = 0.0005;
    let (mut x, mut y) = disk(a, h, 0.0, 0.0, false);
    let disk_n = x.len();
    for i in 0..120 {
        for j in 0..12 {
            x.push(-0.03 + (i as f64 + 0.5) * h);
            y.push(-0.032 + (j as f64 + 0.5) * h);
        }
    }
    let n = x.len();
    let radius = vec![h / 2.0; n];
    let rho: Vec<f64> = (0..n)
        .map(|i| {
            if i < disk_n {
                let r = x[i].hypot(y[i]);
                7850.0 * (1.0 + 0.3 * (-(r / 0.008).powi(2)).exp())
            } else {
                2700.0
            }
        })
        .collect();
    let p: Vec<f64> = rho.iter().map(|r| 1e5 * (r / 2700.0).powi(6)).collect();
    let mat: Vec<f64> = (0..n).map(|i| if i < disk_n { 0.0 } else { 1.0 }).collect();
    let ux: Vec<f64> = x.iter().map(|x| 300.0 * x / a).collect();
    let uy: Vec<f64> = y.iter().map(|y| 300.0 * y / a).collect();
    let frame = Frame {
        time: 12.0e-6,
        axisymmetric: false,
        x: &x,
        y: &y,
        radius: &radius,
        fields: vec![
            Field::scalar("rho", "kg/m^3", &rho),
            Field::scalar("p", "Pa", &p),
            Field::scalar("material", "", &mat),
            Field::vector("u", "m/s", &ux, &uy),
        ],
    };
    let mut opts = PictureOptions::new("rho");
    opts.title = "Planar disk".into();
    render_png(&dir.join("planar_rho.png"), &frame, &opts)?;
    let mut mat_opts = PictureOptions::new("material");
    mat_opts.colormap = Colormap::Qualitative;
    mat_opts.title = "Materials".into();
    render_png(&dir.join("planar_material.png"), &frame, &mat_opts)?;
    let mut p_opts = PictureOptions::new("p");
    p_opts.log_scale = true;
    p_opts.colormap = Colormap::Inferno;
    render_png(&dir.join("planar_p_log.png"), &frame, &p_opts)?;
    let mut u_opts = PictureOptions::new("u");
    u_opts.width = 600;
    u_opts.height = 450;
    render_png(&dir.join("planar_u_small.png"), &frame, &u_opts)?;
    let mut zoom = PictureOptions::new("rho");
    zoom.title = "Edge detail".into();
    zoom.view = Some([0.012, 0.022, -0.004, 0.004]);
    render_png(&dir.join("planar_rho_zoom.png"), &frame, &zoom)?;
    vtk::write_vtp(&dir.join("planar.vtp"), &frame)?;

    // Axisymmetric: a half disk (sphere in r-z) of radius 20 mm resting on
    // a 10 mm thick, 40 mm radius plate.
    let (mut r, mut z) = disk(a, h, 0.0, 0.0305, true);
    let sphere_n = r.len();
    for i in 0..80 {
        for j in 0..20 {
            r.push((i as f64 + 0.5) * h);
            z.push((j as f64 + 0.5) * h);
        }
    }
    let n = r.len();
    let radius = vec![h / 2.0; n];
    let rho: Vec<f64> = (0..n)
        .map(|i| {
            if i < sphere_n {
                let d = r[i].hypot(z[i] - 0.0305);
                7850.0 * (1.0 + 0.3 * (-(d / 0.008).powi(2)).exp())
            } else {
                2700.0 * (1.0 + 0.1 * (z[i] / 0.01))
            }
        })
        .collect();
    let mat: Vec<f64> = (0..n).map(|i| if i < sphere_n { 2.0 } else { 5.0 }).collect();
    let axi = Frame {
        time: 3.5e-6,
        axisymmetric: true,
        x: &r,
        y: &z,
        radius: &radius,
        fields: vec![Field::scalar("rho", "kg/m^3", &rho), Field::scalar("material", "", &mat)],
    };
    let mut opts = PictureOptions::new("rho");
    opts.title = "Sphere on plate".into();
    render_png(&dir.join("axisym_rho.png"), &axi, &opts)?;
    mat_opts.title = String::new();
    render_png(&dir.join("axisym_material.png"), &axi, &mat_opts)?;

    // A long thin strip (1 m × 20 mm, 200 000 sub-pixel particles) with a
    // pressure pulse in GPa and a signed velocity on a diverging map.
    let (nx, ny) = (5000, 40);
    let hs = 1.0 / nx as f64;
    let (mut sx, mut sy) = (Vec::new(), Vec::new());
    for j in 0..ny {
        for i in 0..nx {
            sx.push((i as f64 + 0.5) * hs);
            sy.push((j as f64 + 0.5) * hs);
        }
    }
    let sp: Vec<f64> = sx.iter().map(|x| 2.5e9 * (-((x - 0.6) / 0.05).powi(2)).exp()).collect();
    let su: Vec<f64> =
        sx.iter().map(|x| 400.0 * ((x - 0.6) / 0.05).tanh() * (-((x - 0.6) / 0.1).powi(2)).exp()).collect();
    let zero = vec![0.0; sx.len()];
    let sr = vec![hs / 2.0; sx.len()];
    let strip = Frame {
        time: 0.25e-3,
        axisymmetric: false,
        x: &sx,
        y: &sy,
        radius: &sr,
        fields: vec![
            Field::scalar("p", "Pa", &sp),
            Field::scalar("u_x", "m/s", &su),
            Field::vector("v", "m/s", &su, &zero),
        ],
    };
    let mut opts = PictureOptions::new("p");
    opts.title = "Strip".into();
    render_png(&dir.join("strip_p.png"), &strip, &opts)?;
    let mut opts = PictureOptions::new("u_x");
    opts.colormap = Colormap::Diverging;
    opts.range = Some((-400.0, 400.0));
    opts.view = Some([0.4, 0.8, -0.01, 0.03]);
    render_png(&dir.join("strip_u_zoom.png"), &strip, &opts)?;

    // A profile against an "exact" solution and a conservation history.
    let xs: Vec<f64> = (0..200).map(|i| i as f64 / 199.0).collect();
    let exact: Vec<f64> = xs.iter().map(|x| if *x < 0.5 { 1.0 } else { 0.125 }).collect();
    let sim: Vec<f64> = xs.iter().map(|x| 0.5625 - 0.4375 * ((x - 0.5) / 0.02).tanh()).collect();
    render_lines(
        &dir.join("profile.png"),
        "Sod shock tube, t = 0.200 s",
        "x [m]",
        "ρ [kg/m³]",
        &[
            Series { label: "exact", x: &xs, y: &exact, style: SeriesStyle::Line },
            Series { label: "hefp", x: &xs, y: &sim, style: SeriesStyle::Points },
        ],
        false,
    )?;
    let ts: Vec<f64> = (0..100).map(|i| i as f64 * 1e-7).collect();
    let err: Vec<f64> = ts.iter().map(|t| 1e-14 + 1e-9 * (t * 1e7).powi(2)).collect();
    render_lines(
        &dir.join("energy.png"),
        "Energy conservation",
        "t [s]",
        "|ΔE/E₀|",
        &[Series { label: "", x: &ts, y: &err, style: SeriesStyle::Line }],
        true,
    )?;

    let frames: Vec<PathBuf> =
        ["planar_rho.png", "planar_p_log.png", "planar_material.png"].iter().map(|f| dir.join(f)).collect();
    animate::gif(&frames, &dir.join("planar.gif"), 500)?;
    vtk::write_pvd(&dir.join("run.pvd"), &[(12.0e-6, "planar.vtp".to_string())])?;
    println!("wrote pictures to {}", Path::new(&dir).display());
    Ok(())
}
