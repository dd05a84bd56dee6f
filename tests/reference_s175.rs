//! The S175 containership of the ITTC seakeeping benchmark, from the ShipX Veres files
//! in `../shared/reference-data/s175-veres/` (read there, never copied; these tests
//! print a note and pass when that folder is absent, as on a machine without it).

use std::path::{Path, PathBuf};

use rollrisk::hull::Hull;
use rollrisk::hull::hydrostatics::{FloatingPosition, Hydrostatics};
use rollrisk::hull::mgf::read_mgf;

/// The reference-data folder beside the checkout, when it exists.
pub fn reference_data(sub: &str) -> Option<PathBuf> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference-data")
        .join(sub);
    if p.exists() {
        Some(p)
    } else {
        eprintln!(
            "note: {} not found; reference-data test skipped",
            p.display()
        );
        None
    }
}

/// The S175 hull from its `.mgf` sections floats with the displacement Veres computed
/// from the same sections (input.hyd: 24 609.62 t at T = 9.5 m, ρ = 1.025 t/m³, LCB
/// 84.953 m from the AP, KB 5.207 m) within 1 %.
#[test]
fn val_reference_data_s175_mgf_hydrostatics() {
    let Some(dir) = reference_data("s175-veres") else {
        return;
    };
    let mgf = read_mgf(&dir.join("shipx_geometry.mgf")).unwrap();
    assert_eq!(mgf.offsets.stations.len(), 24);
    assert!((mgf.lpp_m - 175.0).abs() < 1e-9);
    let hull = Hull::from_offsets(&mgf.offsets, 11.0, &dir).unwrap();
    let h = Hydrostatics::compute(&hull, &FloatingPosition::upright(9.5, 87.5)).unwrap();
    let displacement_t = 1.025 * h.volume_m3;
    eprintln!(
        "S175: Δ {displacement_t:.1} t (Veres 24609.6), LCB {:.3} m (84.953), KB {:.3} m (5.207)",
        h.lcb_m, h.kb_m
    );
    assert!((displacement_t - 24609.62).abs() < 0.01 * 24609.62);
    assert!((h.lcb_m - 84.953).abs() < 0.01 * 84.953);
    assert!((h.kb_m - 5.207).abs() < 0.01 * 5.207);
}
