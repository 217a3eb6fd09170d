#!/usr/bin/env python3
"""The ablation table: for each config, its run in runs/ablation/NAME, read from meta.json.

Rows are sorted by the validation error averaged over the last three of the config's epochs (the
test set is not used to choose), with the test MPJPE of those epochs beside it. A longer run of the
same settings serves too: its first `epochs` epochs are the row, because the learning-rate
schedule does not depend on the total. Markdown on stdout.
    tools/ablation_table.py [--runs DIR] CONFIG.json ...
"""
import json
import sys


def row(config_path, runs):
    config = json.load(open(config_path))
    name = config["name"]
    try:
        meta = json.load(open(f"{runs}/{name}/meta.json"))
    except FileNotFoundError:
        return None
    epochs = meta["training"]["history"][: config["epochs"]]
    history = epochs[-3:]
    validation = sum(h["validation_mm"] for h in history) / len(history)
    horizons = meta["evaluation"]["horizons_ms"]
    test = [sum(h["test_mpjpe_mm"][i] for h in history) / len(history) for i in range(len(horizons))]
    seconds = sum(h["seconds"] for h in epochs)
    return {
        "name": name,
        "what": config.get("comment", "").split(": ", 1)[-1].rstrip("."),
        "epochs": len(epochs),
        "validation": validation,
        "test": test,
        "horizons": horizons,
        "minutes": seconds / 60,
        "parameters": meta.get("parameters"),
    }


def main():
    args = sys.argv[1:]
    runs = "runs/ablation"
    if args[:1] == ["--runs"]:
        runs, args = args[1], args[2:]
    rows = [r for r in (row(p, runs) for p in args) if r]
    if not rows:
        sys.exit(f"ablation_table: no finished runs in {runs}")
    rows.sort(key=lambda r: r["validation"])
    horizons = rows[0]["horizons"]
    print("| setting | epochs | parameters | validation mm | test " +
          " / ".join(str(h) for h in horizons) + " ms | minutes |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['what']} | {r['epochs']} | {r['parameters'] or '-'} | {r['validation']:.2f} | " +
              " / ".join(f"{t:.1f}" for t in r["test"]) + f" | {r['minutes']:.0f} |")


if __name__ == "__main__":
    main()
