//! Records the git commit in the binary (for the run manifest), with "-modified" when
//! tracked files differ from it; "unknown" outside a checkout.
fn main() {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = match git(&["rev-parse", "--short=12", "HEAD"]) {
        // Without the optional lock `git status` leaves the index alone (which is watched).
        Some(hash) => match git(&["--no-optional-locks", "status", "--porcelain", "--untracked-files=no"]) {
            Some(changes) if !changes.is_empty() => format!("{hash}-modified"),
            _ => hash,
        },
        None => "unknown".into(),
    };
    println!("cargo:rustc-env=HEFP_COMMIT={commit}");
    println!("cargo:rerun-if-changed=../../.git/HEAD");
    println!("cargo:rerun-if-changed=../../.git/refs/heads");
    println!("cargo:rerun-if-changed=../../.git/index");
    // An edit to any source makes the build "-modified" (a directory is watched whole).
    println!("cargo:rerun-if-changed=..");
}
