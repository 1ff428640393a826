"""OUT/summary.csv, OUT/summary.json and OUT/index.html: one row per input (status, error line, time, each
garment's own scan -> garment distance, notes), made from the ledger and the outfit folders, so that they can be
written again at any time and always say where the whole batch stands."""
import csv
import html
import io
import json
import os

from ..garment_classes import CLASSES
from .ledger import Ledger, write_atomically

COLUMNS = ("name", "input", "kind", "status", "error", "seconds", "attempts", "garments",
           *(f"{cls}_mm" for cls in CLASSES), "body_model", "notes", "outfit")


def _outfit_record(folder: str) -> dict:
    try:
        with open(os.path.join(folder, "outfit.json"), encoding="utf-8") as handle:
            return json.load(handle)
    except (OSError, json.JSONDecodeError):
        return {}


def _row(item, ledger: Ledger) -> dict:
    entry = ledger.entry(item.name) or {}
    state = ledger.state(item, entry)
    row = dict.fromkeys(COLUMNS, "")
    row.update(name=item.name, input=item.path, kind=item.kind, status=state, attempts=entry.get("attempts", 0))
    if state == "failed":
        row.update(error=entry.get("error", ""), seconds=entry.get("seconds", ""))
    if state == "done":
        record = _outfit_record(ledger.outfit_folder(item.name))
        garments = record.get("garments", [])
        row.update(seconds=entry.get("seconds", round(record.get("seconds", 0.0), 2)),
                   garments=" ".join(g["class"] for g in garments), notes=" | ".join(record.get("notes", [])),
                   body_model=record.get("body", {}).get("model", ""), outfit=item.name)
        for garment in garments:
            row[f"{garment['class']}_mm"] = round(garment["metrics"]["scan_to_garment_mm"], 2)
    return row


def summary_rows(inputs: list, ledger: Ledger, done_rows: dict | None = None) -> list:
    """One dict per input, in the batch's order, with COLUMNS as keys. *_mm: the mean distance from the scan
    points labelled as that garment to its fitted mesh (the fit's own measure; empty when not fitted).
    done_rows: name -> row of inputs known done, kept across calls (a done outfit does not change), so that a
    batch of thousands does not read every outfit.json each time one input ends."""
    done_rows = {} if done_rows is None else done_rows
    rows = []
    for item in inputs:
        row = done_rows.get(item.name) or _row(item, ledger)
        if row["status"] == "done":
            done_rows[item.name] = row
        rows.append(row)
    return rows


def counts(rows: list) -> dict:
    return {status: sum(r["status"] == status for r in rows) for status in ("done", "failed", "pending")}


def _csv_text(rows: list) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def _card(row: dict) -> str:
    name = html.escape(row["name"])
    if row["status"] == "done":
        distances = ", ".join(f"{cls} {row[f'{cls}_mm']:.1f} mm" for cls in CLASSES if row[f"{cls}_mm"] != "")
        picture = (f'<a href="{html.escape(row["outfit"])}/viewer.html"><img src="{html.escape(row["outfit"])}/'
                   f'preview.png" alt="{name}" loading="lazy"></a>')
        text = f"{html.escape(distances or 'no garment')}<br>{float(row['seconds']):.0f} s"
    elif row["status"] == "failed":
        picture = '<div class="none">failed</div>'
        text = f'<span class="error">{html.escape(row["error"])}</span>'
    else:
        picture = '<div class="none">not fitted yet</div>'
        text = "pending"
    return (f'<figure class="{row["status"]}">{picture}<figcaption><b>{name}</b><br>{text}</figcaption></figure>')


def _index_html(rows: list, title: str) -> str:
    tally = counts(rows)
    cards = "\n".join(_card(row) for row in rows)
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>
body {{ font: 14px system-ui, sans-serif; margin: 1.5em; background: #fafafa; }}
main {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(440px, 1fr)); gap: 12px; }}
figure {{ margin: 0; background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 6px; }}
figure.failed {{ border-color: #c33; }}
img {{ width: 100%; height: auto; display: block; }}
.none {{ height: 160px; display: flex; align-items: center; justify-content: center; color: #888; }}
.error {{ color: #a11; }}
</style></head><body>
<h1>{html.escape(title)}</h1>
<p>{tally['done']} done, {tally['failed']} failed, {tally['pending']} pending, of {len(rows)}.
Each picture opens the outfit's viewer; summary.csv has the numbers.</p>
<main>
{cards}
</main></body></html>
"""


def write_summary(inputs: list, ledger: Ledger, done_rows: dict | None = None) -> list:
    """Write summary.csv, summary.json and index.html in the batch folder; the rows written (done_rows: as
    summary_rows takes it)."""
    rows = summary_rows(inputs, ledger, done_rows)
    write_atomically(os.path.join(ledger.out, "summary.csv"), _csv_text(rows))
    record = {"format": 1, "counts": counts(rows), "inputs": rows}
    write_atomically(os.path.join(ledger.out, "summary.json"), json.dumps(record, indent=1))
    title = f"smplicit-fit batch: {os.path.basename(os.path.abspath(ledger.out))}"
    write_atomically(os.path.join(ledger.out, "index.html"), _index_html(rows, title))
    return rows
