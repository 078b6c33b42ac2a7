// SPDX-License-Identifier: MIT OR Apache-2.0
//! The committed C header must be exactly what cbindgen generates now from
//! the C-API module (`src/c_api/`). Regenerate after changing the C API:
//! `SIK_UPDATE_HEADER=1 cargo test --test header`.

use std::path::Path;

/// The C-API files in the order their items appear in the header: values,
/// statuses and types first, then the exports by group, then the messages.
const SOURCES: [&str; 7] = [
    "values.rs",
    "status.rs",
    "types.rs",
    "solver.rs",
    "rig.rs",
    "axes.rs",
    "boundary.rs",
];

/// Files of the module that hold no C item (cbindgen would read the files
/// above twice through `mod.rs`'s declarations).
const NOT_IN_HEADER: [&str; 2] = ["mod.rs", "tests.rs"];

#[test]
fn committed_header_matches_cbindgen() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let module = root.join("src/c_api");
    for entry in std::fs::read_dir(&module).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        assert!(
            SOURCES.contains(&name.as_str()) || NOT_IN_HEADER.contains(&name.as_str()),
            "src/c_api/{name} is not listed in tests/header.rs: its items would miss the header"
        );
    }
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut builder = cbindgen::Builder::new().with_config(config);
    for source in SOURCES {
        let path = module.join(source);
        if path.exists() {
            builder = builder.with_src(path);
        }
    }
    let bindings = builder.generate().expect("cbindgen failed on src/c_api/");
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
