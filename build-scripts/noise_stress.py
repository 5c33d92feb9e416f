#!/usr/bin/env python3
"""The noise stress table: for each noisy database that
`armc-experiments noise-records` wrote (one per kind and SNR), runs
`build-scripts/peers.py` (our EcgDetector FMU through armc, and the peers),
and tabulates Se and +P by the EC57 convention (from 5 min, where the noise
starts), with whether each detector is causal. Writes OUT/noise.md and
OUT/noise.json."""

import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import peers  # noqa: E402  (the same peers, labels and causality)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dirs", required=True, help="file listing the noisy databases, one per line")
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--records", nargs="+", default=["118", "119"])
    a = ap.parse_args()
    dirs = [Path(d) for d in Path(a.dirs).read_text().split()]
    out = Path(a.out)
    results = {}
    for d in dirs:
        kind, snr = d.name.split("_")
        snr = float(snr.removesuffix("dB"))
        run = subprocess.run([sys.executable, str(HERE / "peers.py"), "--db", str(d), "--records", *a.records,
                              "--out", str(d / "peers"), "--jobs", str(a.jobs)], capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"noise-stress: peers on {d} failed:\n{run.stderr}")
        row = {}
        for key in ["armc"] + [p[0] for p in peers.PEERS]:
            s = json.loads((d / "peers" / key / "score.json").read_text())["total_ec57"]
            row[key] = (s["se_percent"], s["ppv_percent"])
        results[(kind, snr)] = row
        print(f"noise-stress: {d.name}: ours Se {row['armc'][0]:.2f} +P {row['armc'][1]:.2f}", file=sys.stderr)
    labels = {"armc": ("EcgDetector FMU (ours)", True)}
    labels.update({p[0]: (p[1], p[2]) for p in peers.PEERS})
    keys = list(labels)
    md = [f"# Noise stress test: MIT-BIH {' and '.join(a.records)} with synthesised noise",
          "",
          "Noise models and protocol: experiments/src/noise_stress.rs (EC57 / nst: 5 min clean, then 2 min "
          "noisy and 2 min clean in turn; SNR = 10 log10(S/N), S = A^2/8 from the QRS peak-to-peak "
          "amplitude). Scored by EC57 from 5 min. Se % / +P %; non-causal peers in italics.",
          "",
          "| noise | SNR dB | " + " | ".join(
              (labels[k][0] if labels[k][1] else f"*{labels[k][0]}*") for k in keys) + " |",
          "|---|---|" + "---|" * len(keys)]
    worse = []
    for (kind, snr), row in results.items():
        cells = []
        for k in keys:
            se, ppv = row[k]
            cells.append(f"{se:.2f} / {ppv:.2f}")
            if k != "armc" and labels[k][1] and snr >= 6 and (row["armc"][0] < se or row["armc"][1] < ppv):
                worse.append(f"{kind} {snr:g} dB: {labels[k][0]} {se:.2f} / {ppv:.2f} against ours "
                             f"{row['armc'][0]:.2f} / {row['armc'][1]:.2f}")
        md.append(f"| {kind} | {snr:g} | " + " | ".join(cells) + " |")
    md.append("")
    if worse:
        md.append("Where a causal peer beats ours in Se or +P down to 6 dB:")
        md += [f"- {w}" for w in worse]
    else:
        md.append("Down to 6 dB ours has Se and +P at least as high as every causal peer's.")
    (out / "noise.md").write_text("\n".join(md) + "\n")
    (out / "noise.json").write_text(json.dumps(
        [{"noise": k, "snr_db": s, **{d: {"se": v[0], "ppv": v[1]} for d, v in row.items()}}
         for (k, s), row in results.items()], indent=1) + "\n")
    print("\n".join(md))
    print(out / "noise.md")


if __name__ == "__main__":
    main()
