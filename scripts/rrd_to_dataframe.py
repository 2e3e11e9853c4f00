"""Load a `discs` recording into a pandas DataFrame with Rerun's own Python API.

Usage (rerun-sdk 0.36.3 and datafusion 54 installed, e.g. `pip install rerun-sdk==0.36.3
"datafusion==54.*" pandas`):

    python scripts/rrd_to_dataframe.py bounce.rrd              # print the table's shape and head
    python scripts/rrd_to_dataframe.py bounce.rrd --csv out.csv  # and write it as CSV
    python scripts/rrd_to_dataframe.py bounce.rrd --check      # and check it against the ledger

The table has one row per logged frame: `sim_time_s`, `step`, and one float column per scalar
series of the recording, named by its entity path (`drift/verlet`, `energy/verlet/kinetic`,
`contacts/verlet`, ...). The whole recording, positions included, is
`store.reader(index="sim_time", contents="/**").to_arrow_table()`; see `load_store` below.

`--check` recomputes each run's drift from its logged energies,
(E_kin + E_pot + E_diss - E0) / |E0|, and compares it with the logged drift series: they must
agree to 1e-12 of the energy scale, so the table holds what the run logged.
"""

import argparse
import sys

import rerun as rr

SCALARS = ":Scalars:scalars"
# The drift recomputed from the logged energies must match the logged drift to this.
CHECK_TOLERANCE = 1e-12


def load_store(path):
    """The recording's chunk store."""
    return rr.experimental.RrdReader(path).stream().collect()


def scalars_frame(path):
    """One row per logged frame: sim_time_s, step, and every scalar series as a float column."""
    table = load_store(path).reader(index="sim_time", contents="/**").to_arrow_table()
    df = table.to_pandas()
    out = df[["sim_time", "step"]].copy()
    out["sim_time_s"] = out.pop("sim_time").dt.total_seconds()
    for column in df.columns:
        if column.endswith(SCALARS):
            name = column[1 : -len(SCALARS)]
            out[name] = df[column].map(lambda v: float(v[0]) if v is not None and len(v) else float("nan"))
    return out[["sim_time_s", "step"] + [c for c in out.columns if c not in ("sim_time_s", "step")]]


def check(df):
    """Recompute each run's drift from its energies; return the largest disagreement."""
    runs = [c[len("drift/") :] for c in df.columns if c.startswith("drift/") and c.count("/") == 1]
    if not runs:
        sys.exit("no drift/<run> series in the recording")
    worst = 0.0
    for run in runs:
        parts = [f"energy/{run}/{k}" for k in ("kinetic", "potential", "dissipated")]
        missing = [p for p in parts if p not in df.columns]
        if missing:
            sys.exit(f"run {run}: missing {', '.join(missing)}")
        total = df[parts].sum(axis=1)
        e0 = total.iloc[0]
        scale = abs(e0) if e0 != 0 else 1.0
        recomputed = (total - e0) / scale
        gap = (recomputed - df[f"drift/{run}"]).abs().max()
        print(f"{run}: drift recomputed from the energies agrees to {gap:.1e} over {len(df)} frames")
        worst = max(worst, gap)
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rrd", help="a recording written by discs")
    parser.add_argument("--csv", help="write the table to this CSV file")
    parser.add_argument("--check", action="store_true", help="check the drift against the energies")
    args = parser.parse_args()
    df = scalars_frame(args.rrd)
    print(f"{args.rrd}: {len(df)} frames, {len(df.columns)} columns")
    print(df.head().to_string())
    if args.csv:
        df.to_csv(args.csv, index=False)
        print(f"wrote {args.csv}")
    if args.check:
        worst = check(df)
        if not worst <= CHECK_TOLERANCE:
            sys.exit(f"the drift and the energies disagree by {worst:.1e} (allowed {CHECK_TOLERANCE:.0e})")


if __name__ == "__main__":
    main()
