"""Read every Parquet table of a rollrisk study folder with pyarrow and check the
column names, types, nullability and row counts (interoperability)."""
import json
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

out = Path(sys.argv[1])
study = json.loads((out / "study.json").read_text())
thresholds = [t for t in sys.argv[2].split(",")]
runs, cells = study["runs"], study["cells"]
f64, i64, u64, boolean = pa.float64(), pa.int64(), pa.uint64(), pa.bool_()

expected = {
    "runs.parquet": (runs, {
        "speed_kn": f64, "heading_deg": f64, "t1_s": f64, "hs_m": f64,
        "replicate": u64, "seed": u64, "max_abs_roll_deg": f64, "roll_std_deg": f64,
        "roll_sig_amp_deg": f64,
        **{f"upcross_{t}": i64 for t in thresholds},
        "capsized": boolean, "capsize_time_s": f64, "diverged": boolean,
        "max_lat_acc_m_s2": f64, "mean_speed_kn": f64, "mean_rpm": f64,
        "exposure_s": f64, "cpu_s": f64,
    }),
    "cells.parquet": (cells, {
        "speed_kn": f64, "heading_deg": f64, "t1_s": f64, "hs_m": f64,
        "n_runs": u64, "n_capsized": u64, "exposure_s": f64,
        **{k: f64 for t in thresholds for k in (
            f"p_exceed_{t}", f"p_exceed_{t}_lo", f"p_exceed_{t}_hi",
            f"rate_{t}_per_h", f"rate_{t}_per_h_lo", f"rate_{t}_per_h_hi")},
        **{k: f64 for t in thresholds for k in (
            f"rate_pot_{t}_per_h", f"rate_pot_{t}_per_h_lo", f"rate_pot_{t}_per_h_hi")},
        "expected_max_roll_deg": f64, "pot_threshold_deg": f64, "pot_peaks": u64,
        "pot_shape": f64, "pot_scale_deg": f64,
    }),
    "focusing.parquet": (cells, {
        "speed_kn": f64, "heading_deg": f64, "t1_s": f64, "hs_m": f64,
        "omega_star_rad_s": f64, "te_focus_s": f64, "encounter_peak_period_s": f64,
        "encounter_bandwidth_rad_s": f64, "seaway_roll_period_s": f64, "focusing_index": f64,
    }),
    "imo.parquet": (cells, {
        "speed_kn": f64, "heading_deg": f64, "alpha_deg": f64, "t1_s": f64, "hs_m": f64,
        "te_s": f64, "tr_s": f64, "te_over_tw": f64, "wave_length_over_l": f64,
        "hs_over_l": f64, "surf_riding_speed_limit_kn": f64, "failure_roll_deg": f64,
        "p_dangerous": f64,
        "surf_riding": boolean, "successive_high_waves": boolean,
        "synchronous_rolling": boolean, "parametric_rolling": boolean,
        "imo_dangerous": boolean, "sim_dangerous": boolean, "agree": boolean,
    }),
}

# Where a value may not exist the column is nullable (a null, not a NaN); every other
# column is required.
runs_optional = {"max_abs_roll_deg", "roll_std_deg", "roll_sig_amp_deg",
                 *(f"upcross_{t}" for t in thresholds), "capsize_time_s",
                 "max_lat_acc_m_s2", "mean_speed_kn", "mean_rpm", "exposure_s", "cpu_s"}
nullable = {
    "runs.parquet": runs_optional,
    "cells.parquet": {k for k in expected["cells.parquet"][1]
                      if k not in ("speed_kn", "heading_deg", "t1_s", "hs_m", "n_runs",
                                   "n_capsized", "pot_peaks")},
    "focusing.parquet": {"omega_star_rad_s", "te_focus_s"},
    "imo.parquet": {"surf_riding_speed_limit_kn", "p_dangerous"},
}

failures = []
for name, (rows, columns) in expected.items():
    table = pq.read_table(out / name)
    schema = {f.name: f.type for f in table.schema}
    if list(schema) != list(columns):
        failures.append(f"{name}: columns {list(schema)} != {list(columns)}")
    for col, typ in columns.items():
        if col in schema and schema[col] != typ:
            failures.append(f"{name}: {col} is {schema[col]}, expected {typ}")
    for field in table.schema:
        if field.nullable != (field.name in nullable[name]):
            failures.append(f"{name}: {field.name} nullable is {field.nullable}")
    for col in columns:
        if col in schema and col not in nullable[name] and table.column(col).null_count:
            failures.append(f"{name}: required column {col} holds nulls")
    if table.num_rows != rows:
        failures.append(f"{name}: {table.num_rows} rows, expected {rows}")
    print(f"{name}: {table.num_rows} rows, {len(schema)} columns")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("pyarrow reads every table with the expected columns, types and row counts")
