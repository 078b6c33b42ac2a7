// SPDX-License-Identifier: MIT OR Apache-2.0
//! Synthetic motion tables of any size for the build-cost measurements
//! (benches/evaluate.rs, examples/build_cost.rs): joint angles linear in the
//! knots, or the same with ±5° of deterministic noise at every node.

/// A table in the text format (data/README.md).
pub fn table(planes: usize, elevations: usize, rough: bool) -> String {
    let mut text = String::from(
        "shoulder-ik-table,1\nunit,deg\njoint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\n\
         joint,GH,Y-X'-Y'',g,h,i\ncolumns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n",
    );
    let mut state = 12345u64;
    let mut noise = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as f64 / (1u64 << 31) as f64 - 0.5) * 10.0
    };
    for p in 0..planes {
        let plane = p as f64 * 90.0 / (planes - 1) as f64;
        for e in 0..elevations {
            let elevation = 30.0 + e as f64 * 90.0 / (elevations - 1) as f64;
            let angles = [
                -20.0 - 0.1 * elevation + 0.05 * plane,
                -5.0 - 0.1 * elevation,
                5.0 + 0.2 * elevation,
                40.0 + 0.1 * plane,
                -5.0 - 0.3 * elevation,
                -10.0 + 0.1 * elevation,
                0.2 * plane,
                20.0 + 0.5 * elevation,
                -20.0,
            ];
            text.push_str(&format!("{plane},{elevation}"));
            for angle in angles {
                let value = if rough { angle + noise() } else { angle };
                text.push_str(&format!(",{value:.4}"));
            }
            text.push('\n');
        }
    }
    text
}
