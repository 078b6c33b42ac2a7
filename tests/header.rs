//! The committed C header must be exactly what cbindgen generates now.
//! Regenerate after changing the C API: `SIK_UPDATE_HEADER=1 cargo test --test header`.

use std::path::Path;

#[test]
fn committed_header_matches_cbindgen() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/c_api.rs"))
        .generate()
        .expect("cbindgen failed on src/c_api.rs");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let path = root.join("include/shoulder_ik.h");
    if std::env::var_os("SIK_UPDATE_HEADER").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "include/shoulder_ik.h differs from what cbindgen writes; run \
         `SIK_UPDATE_HEADER=1 cargo test --test header` and commit the header"
    );
}
