"""The benchmark report: Table 2 of the paper in layout (rows: methods; columns: short and long sleeves, lower
and upper garments), a table of the other direction and of skirts, shoes and hair, body error, time per
scan, missed or hallucinated garments; the paper's own values quoted beside ours; charts and a contact sheet."""
import json
import os

import numpy as np

from .evaluate import METHODS

# Paper Table 2 (mm, scan points to the fitted surface), reported on real SIZER scans: not the same data.
PAPER_TABLE2 = {
    "CAPE": {"short lower": 1.15, "short upper": 0.87, "long lower": 1.09, "long upper": 1.35},
    "TailorNet": {"short lower": None, "short upper": 0.32, "long lower": 0.48, "long upper": 0.41},
    "SMPLicit": {"short lower": 0.78, "short upper": 0.46, "long lower": 0.58, "long upper": 0.52},
}
COLUMNS = ("short lower", "short upper", "long lower", "long upper")
OTHER_CLASSES = ("skirt", "shoes", "hair")


def _mean(values):
    values = [v for v in values if v is not None]
    return float(np.mean(values)) if values else None


def table(scans: list) -> dict:
    """Aggregate per method: Table 2 cells (scan -> surface), the other direction, other classes, body, time."""
    out = {}
    for method in METHODS:
        cells, back, others, others_back = {}, {}, {}, {}
        for column in COLUMNS:
            sleeve, part = column.split()
            values, values_back = [], []
            for s in scans:
                if s["sleeves"] != sleeve:
                    continue
                classes = s["methods"][method]["classes"]
                keys = ["upper"] if part == "upper" else ["pants", "skirt"]
                for key in keys:
                    if key in classes:
                        values.append(classes[key]["to_surface_mm"])
                        values_back.append(classes[key]["to_scan_mm"])
            cells[column], back[column] = _mean(values), _mean(values_back)
        for cls in OTHER_CLASSES:
            others[cls] = _mean([s["methods"][method]["classes"].get(cls, {}).get("to_surface_mm") for s in scans])
            others_back[cls] = _mean([s["methods"][method]["classes"].get(cls, {}).get("to_scan_mm") for s in scans])
        out[method] = {
            "table2": cells,
            "other_direction": back,
            "other_classes": others,
            "other_classes_back": others_back,
            "body_error_mm": _mean([s["methods"][method].get("body_error_mm") for s in scans]),
            "seconds_median": float(np.median([s["methods"][method]["seconds"] for s in scans])),
            "missed": sum(len(s["methods"][method].get("missed", [])) for s in scans),
            "hallucinated": sum(len(s["methods"][method].get("hallucinated", [])) for s in scans),
        }
        accuracies = [s["methods"][method]["label_accuracy"] for s in scans if "label_accuracy" in s["methods"][method]]
        if accuracies:
            out[method]["label_accuracy_median"] = float(np.median(accuracies))
    return out


def _fmt(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f}"


def _accuracy_note(summary) -> str:
    accuracy = summary["smplicit-fit unlabelled"].get("label_accuracy_median")
    return "." if accuracy is None else f"; its labels matched the truth on a median {100 * accuracy:.1f} % of points."


def write_report(folder: str, scans: list, machine: dict, settings: dict) -> dict:
    summary = table(scans)
    report = {
        "settings": settings, "machine": machine, "summary": summary, "scans": scans, "paper_table2": PAPER_TABLE2
    }
    with open(os.path.join(folder, "report.json"), "w") as handle:
        json.dump(report, handle, indent=1)
    lines = [
        "# smplicit-fit benchmark (Sizer-style)",
        "",
        f"{len(scans)} scans; {settings.get('data', '')}. Distances in mm, means over labelled scan points.",
        "",
        "## Table 2 layout: scan points -> fitted garment surface (mm)",
        "",
        "| method | short sleeves, lower | short sleeves, upper | long sleeves, lower | long sleeves, upper |",
        "|---|---|---|---|---|",
    ]
    for method in METHODS:
        row = summary[method]["table2"]
        lines.append(f"| {method} | " + " | ".join(_fmt(row[c]) for c in COLUMNS) + " |")
    for name, row in PAPER_TABLE2.items():
        lines.append(
            f"| *{name} (paper, real SIZER scans; not this data)* | " + " | ".join(_fmt(row[c]) for c in COLUMNS) + " |"
        )
    lines += [
        "",
        "The paper's rows are quoted as reported on real SIZER scans with their own segmentations; they are not",
        "measured on this data and are not comparable number for number.",
        "",
        "## The other direction (fitted surface -> scan points, mm), other garments, body, time",
        "",
        "| method | short lower | short upper | long lower | long upper | skirt | shoes | hair | body error (mm) "
        "| time/scan (s, median) | missed | hallucinated |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for method in METHODS:
        s = summary[method]
        lines.append(
            f"| {method} | " + " | ".join(_fmt(s["other_direction"][c]) for c in COLUMNS) + " | "
            + " | ".join(_fmt(s["other_classes"][c]) for c in OTHER_CLASSES)
            + f" | {_fmt(s['body_error_mm'], 1)} | {s['seconds_median']:.0f} | {s['missed']} | {s['hallucinated']} |"
        )
    lines += [
        "",
        "Skirt, shoes and hair columns are scan -> surface distances. 'body only' takes the fitted naked body as",
        "the clothed surface; 'body + offsets' displaces each body vertex along its normal (smoothness-regularised);",
        "both use, for each garment, the part of their surface nearest to that garment's scan points. Times of the",
        "baselines count the body fit they start from. Missed/hallucinated: garments in the ground truth not",
        "fitted, and fitted garments not in the ground truth. 'smplicit-fit unlabelled' fits the scan without its",
        "labels (the default recipe segments it) and is scored against the true labels" + _accuracy_note(summary),
        "",
        f"Machine: {machine}",
        "",
        "![chart](table2.png)",
        "",
        "![scans](contact_sheet.png)",
    ]
    with open(os.path.join(folder, "report.md"), "w") as handle:
        handle.write("\n".join(lines) + "\n")
    chart(summary, os.path.join(folder, "table2.png"))
    return report


def chart(summary, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 3.6), dpi=100)
    width = 0.8 / len(METHODS)
    x = np.arange(len(COLUMNS))
    for k, method in enumerate(METHODS):
        values = [summary[method]["table2"][c] or 0 for c in COLUMNS]
        ax.bar(x + k * width, values, width, label=method)
    ax.set_xticks(x + width * (len(METHODS) - 1) / 2)
    ax.set_xticklabels(COLUMNS)
    ax.set_ylabel("scan -> surface (mm)")
    ax.set_title("Table 2 layout, this benchmark's scans")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
