#!/usr/bin/env python3
"""The ablation table: for each config, its run in runs/ablation/NAME, read from meta.json.

Rows are sorted by the validation error averaged over the last three epochs (the test set is
not used to choose), with the test MPJPE of those epochs beside it. Markdown on stdout.
    tools/ablation_table.py CONFIG.json ...
"""
import json
import sys


def row(config_path):
    config = json.load(open(config_path))
    name = config["name"]
    try:
        meta = json.load(open(f"runs/ablation/{name}/meta.json"))
    except FileNotFoundError:
        return None
    history = meta["training"]["history"][-3:]
    validation = sum(h["validation_mm"] for h in history) / len(history)
    horizons = meta["evaluation"]["horizons_ms"]
    test = [sum(h["test_mpjpe_mm"][i] for h in history) / len(history) for i in range(len(horizons))]
    seconds = sum(h["seconds"] for h in meta["training"]["history"])
    return {
        "name": name,
        "what": config.get("comment", "").split(": ", 1)[-1].rstrip("."),
        "epochs": meta["training"]["epochs"],
        "validation": validation,
        "test": test,
        "horizons": horizons,
        "minutes": seconds / 60,
        "parameters": meta.get("parameters"),
    }


def main():
    rows = [r for r in (row(p) for p in sys.argv[1:]) if r]
    if not rows:
        sys.exit("ablation_table: no finished runs in runs/ablation")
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
