"""What a batch fits: scan files, folders of them, globs, photo folders and CSV manifests with per-input options,
turned into one `BatchInput` per outfit folder, each with a name that is unique in the batch."""
import csv
import glob
import os
from dataclasses import dataclass, field

from ..errors import InputError
from ..scans import SCAN_EXTENSIONS

PHOTO_EXTENSIONS = (".jpg", ".jpeg", ".png")
MANIFEST_COLUMNS = ("input", "name", "labels", "joints", "units", "up", "height", "masks", "garments", "recipe",
                    "seed")
UNITS = ("m", "cm", "mm")
UP_AXES = ("+x", "-x", "+y", "-y", "+z", "-z")


@dataclass(frozen=True)
class BatchInput:
    """One thing to fit: a scan file (kind 'scan') or a folder of photos (kind 'photos'), the name of its outfit
    folder in the batch's --out, and the options that differ from the batch's (a manifest's columns)."""

    name: str
    kind: str  # "scan" or "photos"
    path: str  # absolute
    options: dict = field(default_factory=dict, hash=False, compare=True)  # column -> value, parsed


def _is_scan(path: str) -> bool:
    return os.path.isfile(path) and path.lower().endswith(SCAN_EXTENSIONS)


def _photos_in(folder: str) -> list:
    return [name for name in os.listdir(folder) if name.lower().endswith(PHOTO_EXTENSIONS)]


def _from_path(path: str, given_as: str) -> list:
    """(kind, absolute path) for a file or folder a user named."""
    if _is_scan(path):
        return [("scan", os.path.abspath(path))]
    if os.path.isdir(path):
        scans = sorted(os.path.join(path, name) for name in os.listdir(path) if _is_scan(os.path.join(path, name)))
        if scans:
            return [("scan", os.path.abspath(scan)) for scan in scans]
        if _photos_in(path):
            return [("photos", os.path.abspath(path))]
        raise InputError(f"{given_as}: the folder holds no scan ({', '.join(SCAN_EXTENSIONS)}) and no photos")
    if os.path.isfile(path):
        raise InputError(f"{given_as}: not a scan ({', '.join(SCAN_EXTENSIONS)}), a folder or a .csv manifest")
    raise InputError(f"{given_as}: no such file or folder")


def _option(column: str, text: str, where: str, base: str):
    """A manifest cell, parsed and checked; paths are relative to the manifest's folder."""
    if column in ("labels", "joints", "masks"):
        path = os.path.normpath(os.path.join(base, text))
        if not os.path.exists(path):
            raise InputError(f"{where}: {column} {text!r} not found")
        return path
    if column == "units" and text not in UNITS:
        raise InputError(f"{where}: units {text!r}; use one of {', '.join(UNITS)}")
    if column == "up" and text not in UP_AXES:
        raise InputError(f"{where}: up {text!r}; use one of {', '.join(UP_AXES)}")
    if column in ("height", "seed"):
        try:
            value = float(text) if column == "height" else int(text)
        except ValueError:
            raise InputError(f"{where}: {column} {text!r} is not a number")
        if (column == "height" and not 0.5 <= value <= 2.5) or (column == "seed" and value < 0):
            raise InputError(f"{where}: {column} {text} is out of range "
                             f"({'0.5-2.5 m' if column == 'height' else '0 or more'})")
        return value
    if column == "garments":
        return [g.strip() for g in text.split(",") if g.strip()]
    return text


def read_manifest(path: str) -> list:
    """(kind, path, name or None, options) per row of a CSV manifest: a header with an `input` column (a scan
    file or photo folder, relative to the manifest) and any of MANIFEST_COLUMNS; empty cells mean the batch's
    own options."""
    base = os.path.dirname(os.path.abspath(path))
    try:
        with open(path, newline="", encoding="utf-8-sig") as handle:
            rows = list(csv.DictReader(handle))
            header = rows[0].keys() if rows else []
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise InputError(f"{path}: cannot read the manifest ({error})")
    if not rows:
        raise InputError(f"{path}: the manifest has no rows (a header with an `input` column, then one row per input)")
    unknown = [c for c in header if c not in MANIFEST_COLUMNS]
    if "input" not in header or unknown:
        raise InputError(f"{path}: columns {', '.join(unknown) or '(no input column)'} not understood; "
                         f"use input and any of {', '.join(MANIFEST_COLUMNS[1:])}")
    entries = []
    for line, row in enumerate(rows, start=2):
        where = f"{path} line {line}"
        if None in row:
            raise InputError(f"{where}: more cells than the header has columns")
        cells = {k: (v or "").strip() for k, v in row.items()}
        if not cells["input"]:
            raise InputError(f"{where}: no input")
        found = _from_path(os.path.join(base, cells["input"]), where)
        if len(found) != 1:
            raise InputError(f"{where}: {cells['input']} is a folder of {len(found)} scans; a manifest row is one "
                             "scan file or one photo folder")
        kind, input_path = found[0]
        options = {c: _option(c, v, where, base) for c, v in cells.items() if v and c not in ("input", "name")}
        if kind == "scan" and {"height", "masks"} & options.keys():
            raise InputError(f"{where}: height and masks are for photo folders, and {cells['input']} is a scan")
        if kind == "photos" and {"labels", "joints", "units", "up"} & options.keys():
            raise InputError(f"{where}: labels, joints, units and up are for scans, and {cells['input']} is photos")
        entries.append((kind, input_path, cells.get("name") or None, options))
    return entries


def _unique_names(entries: list) -> list:
    """Outfit folder names: a given name, else the scan's stem (a photo folder's name); inputs whose stems clash
    take the path from their common folder, with '-' for '/', so that no two outfits share a folder."""
    names = [name or os.path.splitext(os.path.basename(path))[0] for _, path, name, _ in entries]
    clashing = {n for n in names if names.count(n) > 1}
    if clashing:
        paths = [path for kind, path, name, _ in entries]
        common = os.path.commonpath([os.path.dirname(p) for p in paths]) if len(paths) > 1 else ""
        names = [name if given or name not in clashing else
                 os.path.splitext(os.path.relpath(path, common))[0].replace(os.sep, "-")
                 for name, (_, path, given, _) in zip(names, entries)]
    for name in names:
        if not name or name.startswith(".") or os.sep in name:
            raise InputError(f"outfit name {name!r} cannot be a folder name; give the input a name in a manifest")
    seen = {}
    for name, (_, path, _, _) in zip(names, entries):
        if name in seen and seen[name] != path:
            raise InputError(f"two inputs would be written to the same outfit folder {name!r}: {seen[name]} and "
                             f"{path}; give them names in a manifest")
        seen[name] = path
    return names


def collect_inputs(arguments: list) -> list:
    """BatchInputs from the command line's INPUTS, in the order given (a folder's scans sorted by name): scan
    files, folders of scans, a folder of photos, globs (quoted, so the shell leaves them) and .csv manifests. The
    same input named twice is fitted once."""
    entries = []
    for argument in arguments:
        if argument.lower().endswith(".csv") and os.path.isfile(argument):
            entries.extend(read_manifest(argument))
            continue
        if glob.has_magic(argument):
            matches = sorted(glob.glob(argument, recursive=True))
            if not matches:
                raise InputError(f"{argument}: no file or folder matches")
            paths = [(m, m) for m in matches]
        else:
            paths = [(argument, argument)]
        for path, given_as in paths:
            entries.extend((kind, p, None, {}) for kind, p in _from_path(path, given_as))
    if not entries:
        raise InputError("no inputs: give scan files, folders, globs or a .csv manifest")
    unique, seen = [], set()
    for entry in entries:
        key = (entry[1], entry[2])
        if key not in seen:
            seen.add(key)
            unique.append(entry)
    names = _unique_names(unique)
    return [BatchInput(name, kind, path, options) for name, (kind, path, _, options) in zip(names, unique)]
