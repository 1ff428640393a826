"""bench/RESULTS.md from the JSON files the benchmark scripts wrote in bench/results/, then the hand-written
bench/history.md (earlier runs, other machines) copied as it is under "History and per-machine notes".

Run: python bench/summarise.py
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")


def load(name):
    path = os.path.join(RESULTS, f"{name}.json")
    if not os.path.isfile(path):
        return None
    with open(path) as handle:
        return json.load(handle)


def describe(machine) -> str:
    """A machine in words; times depend most on whether the garment networks run in bfloat16 hardware."""
    if not machine:
        return "an unrecorded machine"
    bf16 = machine.get("bf16_hardware")
    kind = {True: "bfloat16 hardware", False: "no bfloat16 hardware (float32 networks)"}.get(
        bf16, "bfloat16 hardware not recorded")
    return f"{machine.get('cpu_model') or machine.get('processor')}, {machine.get('cpu_count')} cores, {kind}"


def fmt(value, digits=1, unit=""):
    return "–" if value is None else f"{value:.{digits}f}{unit}"


def photos_section(photos) -> list:
    s = photos["summary"]
    t = s["seconds_median"]
    steps = ", ".join(f"{k} {t[k]:.0f} s" for k in ("read", "features", "matching", "mapping", "masks", "dense",
                                                        "colour", "fit") if k in t)
    garments = ", ".join(f"{c} {v:.1f} mm" for c, v in s["scan_to_garment_mm_median"].items())
    masks = "detected masks" if photos["masks"] == "detected" else "the true masks (`--masks truth`)"
    return [f"## Photos to outfit, {masks} (`bench/bench_photos.py`)", "",
            f"{len(photos['sets'])} synthetic sets of {photos['views']} photos ({photos['size']} px long side), "
            f"{masks}, `--height` given; the exact scans fitted unlabelled for comparison.", "",
            "| measure | median | target |", "|---|---|---|",
            f"| views registered | {100 * s['registered_share_median']:.0f} % | ≥ 90 % |",
            f"| camera centres after a similarity, of the height | {s['centre_error_pct_height_median']:.3f} % "
            "| ≤ 1 % |",
            f"| focal length | {s['focal_error_pct_median']:.3f} % | ≤ 1 % |",
            f"| person surface within 10 mm: accuracy / completeness | "
            f"{100 * s['surface_accuracy_within_10mm_median']:.0f} % / "
            f"{100 * s['surface_completeness_within_10mm_median']:.0f} % | |",
            f"| body error: photos / exact scan (unlabelled) | {s['body_error_mm_median']:.1f} mm / "
            f"{s['exact_scan_body_error_mm_median']:.1f} mm (ratio {s['body_error_ratio_median']:.2f}) | "
            "ratio ≤ 1.5 |",
            f"| true garment points → fitted garment | {garments} | ≤ 10 mm |",
            f"| end to end | {t['total']:.0f} s ({steps}) | ≤ 300 s |", "",
            f"Measured on {describe(photos['machine'])}.", ""]


def avatar_section(avatar) -> list:
    s = avatar["summary"]
    rows = avatar["rows"]
    skin = {p: 100 * s[f"inside_share_{p}_skinning_max"] for p in ("t-pose", "walk")}
    pushed = {p: 100 * s[f"inside_share_{p}_max"] for p in ("t-pose", "walk")}
    layered = [(r["name"], c, v) for r in rows for c, v in r["extract_again_mm"].items() if v["layered"]]
    exact = [v for r in rows for v in r["extract_again_mm"].values() if not v["layered"]]
    lines = ["## Avatar, repose, edit (`bench/bench_avatar.py`)", "",
             f"{len(rows)} outfits (the example scan and {len(rows) - 1} wardrobe scans, `scan-fast`), each written "
             "as `fit`, `repose` (t-pose, walk) and `edit` write it.", "",
             "| measure | result | target |", "|---|---|---|"]
    if "validator_errors" in s:
        lines.append(f"| gltf-validator on {s['validated_files']} avatar.glb files | {s['validator_errors']} errors, "
                     f"{s['validator_warnings']} warnings | 0, 0 |")
    lines += [
        f"| garment vertices > 3 mm inside the body after repose to t-pose / walk, worst outfit | "
        f"{pushed['t-pose']:.2f} % / {pushed['walk']:.2f} % (skinning alone {skin['t-pose']:.2f} % / "
        f"{skin['walk']:.2f} %) | ≤ 2 % |",
        f"| repose to the fitted pose: largest vertex change | {s['repose_fitted_mm_max']:.1e} mm | ≤ 0.1 mm |",
        f"| edit with no change (a code value set to its own): largest change | {s['edit_unchanged_mm_max']:.1e} mm "
        "| ≤ 0.1 mm |",
        f"| a garment extracted again from its code, as an edit does: not layered | "
        f"{max(v['max'] for v in exact):.1e} mm largest ({len(exact)} garments) | |"]
    if layered:
        lines.append(f"| the same, garments the fit's layering lowered under another | "
                     f"{min(v['share_within_0.1mm'] for _, _, v in layered):.0%}–"
                     f"{max(v['share_within_0.1mm'] for _, _, v in layered):.0%} of vertices within 0.1 mm, up to "
                     f"{max(v['max'] for _, _, v in layered):.0f} mm ({len(layered)} garments) | |")
    lines += [
        f"| writing the outfit folder (meshes, avatar.glb, viewer.html, turntable.gif, preview) | "
        f"{s['save_seconds_median']:.1f} s median | |"]
    if rows and "blender" in rows[0]:
        worst = max(r["blender"]["weight_sum_error"] for r in rows)
        lines.append(f"| Blender 3.4 import of the fits' avatars | {sum(r['blender']['armatures'] == 1 for r in rows)}"
                     f" of {len(rows)} with one armature; vertex weights sum to 1 ± {worst:.0e} | |")
    lines += ["", f"Measured on {describe(avatar['machine'])}.", ""]
    return lines


def decoder_section(decoder) -> list:
    """The garment decoder's rate against the machine's bfloat16 GEMM rate, from bench_decoder.py's JSON."""
    lines = ["## Garment decoder (`bench/bench_decoder.py`)", "",
             f"The {decoder['class']} network on {decoder['points_per_call']} points in chunks of {decoder['chunk']}; "
             "extraction: the path mesh extraction takes (no gradient); fit: the path the fit's stages take.", "",
             "| threads | bf16 GEMM | extraction bf16 | extraction float32 | fit bf16 | fit float32 |",
             "|---|---|---|---|---|---|"]
    for threads, row in decoder["threads"].items():
        width, gemm = next(iter(row["gemm_bf16_gflops"].items()))  # at the decoder's own width
        rates = [row["decoder"][k] for k in ("extraction_bf16", "extraction_float32", "fit_bf16", "fit_float32")]
        cells = [f"{r['points_per_s'] / 1000:.0f}k pts/s ({r['share_of_bf16_gemm']:.0%})" for r in rates]
        lines.append(f"| {threads} | {gemm:.0f} GFLOP/s (width {width}) | " + " | ".join(cells) + " |")
    targets = decoder["targets"]
    lines += ["", f"Targets: bfloat16 ≥ {targets['bf16_share_of_gemm']:.0%} of the GEMM rate, float32 ≥ "
              f"{targets['float32_points_per_s'] / 1000:.0f}k points a second. Measured on "
              f"{describe(decoder['machine'])}.", ""]
    return lines


def batch_section(batch) -> list:
    """`smplicit-fit batch --jobs N` against one process per scan, from bench_batch.py's JSON."""
    separate, run = batch["separate"], batch["batch"]
    return ["## Many scans (`bench/bench_batch.py`)", "",
            f"{batch['scans']} wardrobe scans ({batch['data']}), recipe `{batch['recipe']}`: one `smplicit-fit SCAN` "
            f"process per scan, one after another, against `smplicit-fit batch --jobs {batch['jobs']}`, in one run.",
            "", "| measure | result | target |", "|---|---|---|",
            f"| separate processes: total, median a scan | {separate['total_s']:.0f} s, "
            f"{separate['median_s']:.1f} s | |",
            f"| batch --jobs {batch['jobs']}: total; median an input in a warm worker (fit alone) | "
            f"{run['total_s']:.0f} s; {run['median_input_s']:.1f} s ({run['median_fit_s']:.1f} s) | |",
            f"| throughput, batch / separate | {batch['throughput_ratio']:.2f}× ({run['scans_per_hour']:.0f} against "
            f"{separate['scans_per_hour']:.0f} scans an hour) | ≥ {batch['target_ratio']}× |",
            f"| outfits with the same fitted meshes, byte for byte | {batch['same_outfits']} of {batch['scans']} "
            "| all |",
            "", f"Measured on {describe(batch['machine'])}.", ""]


def segment_section(segment) -> list:
    """Scans without labels, from bench_segment.py's JSON: accuracy, IoU, the unlabelled fits' cost per class."""
    s, targets = segment["summary"], segment["targets"]
    lines = ["## Scans without labels (`bench/bench_segment.py`)", "",
             f"{segment['data']['scans']} held-out wardrobe scans (seed {segment['data']['seed']}; colours, noise, "
             "holes, gaps under the arms and between the legs, missing soles, supports, some bare torsos and legs), "
             f"each fitted with recipe `{segment['recipe']}` with its labels, without labels with its colours, and "
             "without either. Labels: the fit's labels.npy against the truth.", "",
             "| measure | with colour | without colour | target |", "|---|---|---|---|",
             f"| vertex accuracy, median | {s['colour']['accuracy_median']:.1%} | "
             f"{s['colourless']['accuracy_median']:.1%} | ≥ {targets['accuracy_colour_median']:.0%} with colour, "
             f"≥ {targets['accuracy_colourless_median']:.0%} without |",
             f"| vertex accuracy, worst | {s['colour']['accuracy_worst']:.1%} | "
             f"{s['colourless']['accuracy_worst']:.1%} | ≥ {targets['accuracy_colourless_worst']:.0%} without |"]
    for name, target in targets["iou"].items():
        cells = [fmt(s[v]["iou"].get(name), 2) if s[v]["iou"].get(name) is not None else "–"
                 for v in ("colour", "colourless")]
        lines.append(f"| IoU {name} | {cells[0]} | {cells[1]} | ≥ {target} |")
    lines.append(f"| scans with a garment they do not wear | {s['colour']['scans_with_extra_garment']} | "
                 f"{s['colourless']['scans_with_extra_garment']} | ≤ 1 in 20 |")
    lines.append(f"| segment stages' seconds in a fit (median) | {s['colour']['segment_seconds_median']:.1f} s | "
                 f"{s['colourless']['segment_seconds_median']:.1f} s | ≤ {targets['segment_seconds']:.0f} s |")
    rules = s.get("colourless-rules")
    if rules:
        lines += ["", f"The rules (`method = \"rules\"`) on the same scans without colour: vertex accuracy median "
                  f"{rules['accuracy_median']:.1%}, worst {rules['accuracy_worst']:.1%}; a garment the scan does not "
                  f"wear on {rules['scans_with_extra_garment']} scans."]
    lines += ["", "Scan → garment error per class, median mm: labelled fit / unlabelled with colour / without; "
              f"in brackets the scans within {targets['error_ratio']}× (or +{targets['error_margin_mm']:.0f} mm) "
              "of the labelled fit.", "", "| class | labelled | unlabelled, colour | unlabelled, no colour |",
              "|---|---|---|---|"]
    for cls, row in s["colour"]["error_ratio"].items():
        cells = []
        for version in ("colour", "colourless"):
            e = s[version]["error_ratio"][cls]
            value = "–" if e["unlabelled_mm_median"] is None else f"{e['unlabelled_mm_median']:.1f}"
            missed = f", {e['missed']} not fitted" if e["missed"] else ""
            cells.append(f"{value} ({e['within_target']} of {e['scans']}{missed})")
        lines.append(f"| {cls} | {row['labelled_mm_median']:.1f} | {cells[0]} | {cells[1]} |")
    lines += ["", f"Fit time, median: {s['labelled_seconds_median']:.0f} s labelled, "
              f"{s['colour']['seconds_median']:.0f} s and {s['colourless']['seconds_median']:.0f} s unlabelled. "
              f"Measured on {describe(segment['machine'])}.", ""]
    return lines


def random_codes_cell(entry) -> str:
    """The garment table's random-codes cell: valid of seeds drawn as `sample --random` draws them, and before."""
    r = entry.get("random_codes")
    if not r:
        return f"{entry['random_valid']:.0%}" if "random_valid" in entry else "–"
    before = r.get("unbounded_single_draw")
    return f"{r['valid']} of {r['count']}" + (f" (before: {before['valid']})" if before else "")


def random_codes_notes(classes) -> list:
    measured = {cls: e["random_codes"] for cls, e in classes.items() if "random_codes" in e}
    if not measured:
        return []
    r = next(iter(measured.values()))
    lines = [f"Random codes: seeds {r['seeds'][0]}–{r['seeds'][1]} of `smplicit-fit sample CLASS --random --seed S` "
             f"at {r['resolution']}³ on the default body ({r['sampler']}); valid: at least {r.get('min_faces', 5000)} "
             "faces, one main "
             "component and a plausible extent. \"Before\": the same seeds as one draw from the whole Gaussian, "
             "as `sample --random` drew them until the truncation."]
    redrawn = [f"{cls} {', '.join(map(str, e['redrawn_seeds']))}" for cls, e in measured.items() if e["redrawn_seeds"]]
    lines.append(f"Seeds whose first draw gave no garment and were drawn again: {'; '.join(redrawn) or 'none'}.")
    before = [f"{cls} {', '.join(map(str, e['unbounded_single_draw']['invalid_seeds']))}"
              for cls, e in measured.items() if e.get("unbounded_single_draw", {}).get("invalid_seeds")]
    if before:
        lines.append(f"Invalid before: {'; '.join(before)}.")
    machines = {describe(e.get("machine")) for e in measured.values()}
    return lines + [f"Measured on {', '.join(sorted(machines))}.", ""]


def main():
    lines = ["# Measured numbers", "", "Written by `python bench/summarise.py` from `bench/results/*.json`; every",
             "number comes from the script named beside it, on the machine recorded in its JSON (2 cores).", ""]
    body = load("body")
    if body:
        lines += ["## Body layer (`bench/bench_body.py`)", "", "| measure | median | target |", "|---|---|---|",
                  f"| forward + backward, batch 1 | {fmt(1000 * body['forward_backward_batch1']['median_s'])} ms "
                  "| ≤ 25 ms |",
                  f"| forward, batch 1, no grad | {fmt(1000 * body['forward_batch1_no_grad']['median_s'])} ms | |",
                  f"| unpose 100k points | {fmt(1000 * body['unpose_100k']['median_s'])} ms | ≤ 150 ms |",
                  f"| pose 100k points | {fmt(1000 * body['pose_100k']['median_s'])} ms | |", ""]
    wardrobe = load("wardrobe")
    if wardrobe:
        lines += ["## Wardrobe (`bench/bench_wardrobe.py`)", "",
                  f"{wardrobe['garments']} garments (all classes, 50k distance samples each) "
                  f"with {wardrobe['jobs']} processes: "
                  f"**{wardrobe['garments_per_s']:.2f} garments/s** (target ≥ 2); a labelled 50k-vertex scan: "
                  f"{fmt(wardrobe.get('scan_s_median'))} s.", ""]
    extract = load("extract")
    if extract:
        lines += ["## Mesh extraction at 256³ (`bench/bench_extract.py`)", "",
                  "| class | coarse-to-fine | evaluations | without the children's test | dense grid |",
                  "|---|---|---|---|---|"]
        for cls, e in extract["classes"].items():
            dense = f"{e['dense_s']:.1f} s ({e['speedup']:.0f}× slower)" if "dense_s" in e else ""
            without = ""
            if "without_child_test_s" in e and e.get("child_lipschitz") is not None:
                same = "same mesh" if e["same_mesh_without_child_test"] else "a different mesh"
                without = f"{e['without_child_test_s']:.2f} s, {e['without_child_test_evaluations']} ({same})"
            elif "without_child_test_s" in e:
                without = f"not used (field clipped at {e['clip_mm']:.0f} mm)"
            host = (f" (host took {100 * e['stolen_share']:.0f} % of the CPU)"
                    if (e.get("stolen_share") or 0) >= 0.05 else "")
            lines.append(f"| {cls} | {e['median_s']:.2f} s{host} | {e['evaluations']} | {without} | {dense} |")
        lines += ["", f"Target ≤ 2 s a garment; measured on {describe(extract.get('machine'))}.", ""]
    model = load("garment_model")
    if model:
        lines += ["## Garment models (`bench/bench_garment_model.py`)", "",
                  "| class | held-out two-way distance | target | genus match | random codes valid | other |",
                  "|---|---|---|---|---|---|"]
        for cls, e in model["classes"].items():
            r = e.get("reconstruction")
            other = []
            if "pc1_sleeve_r" in e:
                other.append(f"PC1 vs sleeve r = {e['pc1_sleeve_r']:.2f}")
            if "pc1_length_r" in e:
                other.append(f"PC1 vs leg length r = {e['pc1_length_r']:.2f}")
            if "interpolation_valid" in e:
                other.append(f"interpolation valid {e['interpolation_valid']:.0%}")
            if "retargeting_outside" in e:
                other.append(f"retargeting outside body {min(e['retargeting_outside']):.1%} (worst of 5)")
            if r:
                genus = fmt(None if r['genus_match'] != r['genus_match'] else 100 * r['genus_match'], 0, '%')
                distance, target = f"{r['mean_two_way_mm']:.2f} mm", f"≤ {r['target_mm']} mm"
            else:
                genus = distance = target = "–"
            lines.append(f"| {cls} | {distance} | {target} | {genus} | {random_codes_cell(e)} | {'; '.join(other)} |")
        lines.append("")
        for cls, e in model["classes"].items():
            if "reconstruction" not in e:
                continue
            per_type = ", ".join(f"{t} {v:.2f}" for t, v in e["reconstruction"]["per_type_mm"].items())
            settings = e.get("settings", {})
            random = "" if "random_codes" in e else f"{settings.get('random')} random samples; "
            lines.append(f"- {cls} per type (mm): {per_type}; {settings.get('per_type')} held-out garments per type at "
                         f"{settings.get('resolution')}³, {settings.get('iterations')} z steps; {random}"
                         f"on {describe(e.get('machine', model.get('machine')))}")
        lines.append("")
        lines += random_codes_notes(model["classes"])
    training = load("train")
    if training:
        lines += ["## Training cost (`bench/bench_train.py`)", "",
                  "A step's median time and the wardrobe's rate, each multiplied out to the recipe's iterations and "
                  "garments (data: the workers' start once, then the rate between a sample of "
                  f"{training['garments_timed']} garments "
                  f"and one of {3 * training['garments_timed']}).", "",
                  "| class | iterations × points | step (as the recipe) | step (float32) | data "
                  "| total (as the recipe) | total (float32) |",
                  "|---|---|---|---|---|---|---|"]
        for cls, e in training["classes"].items():
            precision = "bfloat16 autocast" if e["recipe_bf16"] else "float32"
            lines.append(f"| {cls} | {e['iterations']} × {e['points_per_garment']} | "
                         f"{e['step_recipe']['median_s']:.2f} s ({precision}) | "
                         f"{e['step_float32']['median_s']:.2f} s | {60 * e['data_hours']:.0f} min | "
                         f"{e['hours_recipe']:.2f} h | {e['hours_float32']:.2f} h |")
        lines += ["", f"All {len(training['classes'])} classes: **{training['total_hours_recipe']:.1f} h** as the "
                  f"recipes say, {training['total_hours_float32']:.1f} h "
                  f"in float32 (target ≤ {training['target_hours']:.0f} h), on {describe(training['machine'])}.", ""]
    fit = load("fit")
    if fit:
        s = fit["summary"]
        lines += ["## Scan fitting (`bench/bench_fit.py`)", ""]
        if any(recipe in s for recipe in ("scan", "scan-fast")):
            lines += ["| recipe | time (median) | body error | scan → garment (median per class) |",
                      "|---|---|---|---|"]
            for recipe in ("scan", "scan-fast"):
                if recipe in s:
                    per = ", ".join(f"{c} {v:.1f} mm" for c, v in s[recipe]["scan_to_garment_mm_median"].items())
                    stolen = s[recipe].get("cpu_stolen_share_median")
                    busy = "" if stolen is None else f" ({100 * stolen:.0f}% of the CPU taken by the host)"
                    lines.append(f"| {recipe} | {s[recipe]['seconds_median']:.0f} s{busy} | "
                                 f"{s[recipe]['body_error_mm_median']:.1f} mm | {per} |")
            lines.append("")
        if "robust_success" in s:
            lines.append(f"Arbitrary yaw / either up axis: {100 * s['robust_success']:.0f}% of {len(fit['robust'])} "
                         "scans with body error ≤ 40 mm (target ≥ 95%).")
        if "segmentation_accuracy_median" in s:
            lines.append(f"Automatic segmentation: {100 * s['segmentation_accuracy_median']:.0f}% of vertices "
                         f"labelled as in the truth (median of {len(fit['segment'])} unlabelled scans, worst "
                         f"{100 * min(r['accuracy'] for r in fit['segment']):.0f}%; target ≥ 85%).")
        data = fit.get("data", "")
        source = (f"wardrobe scans made by the bench ({data.split(', ')[1]})" if data.startswith("made") else
                  f"the scans in `{os.path.basename(data.rstrip('/')) or data}`")
        lines += ["", f"Measured on {describe(fit['machine'])}, {source}."]
        for part, other in fit.get("part_machines", {}).items():
            lines.append(f"The {part} part was carried over from an earlier run on {describe(other)}.")
        lines.append("")
    for photos in (load("photos"), load("photos_truth_masks")):
        if photos:
            lines += photos_section(photos)
    for name, section in (("avatar", avatar_section), ("decoder", decoder_section), ("batch", batch_section),
                          ("segment", segment_section)):
        result = load(name)
        if result:
            lines += section(result)
    sizer = load(os.path.join("sizer-like", "report"))
    if sizer:
        lines += ["## Sizer-style benchmark (`smplicit-fit bench`)", "",
                  f"{len(sizer['scans'])} scans ({sizer['settings'].get('data')}); "
                  "full report with the paper's values beside ours "
                  "in [results/sizer-like/report.md](results/sizer-like/report.md).", "",
                  "| method | short lower | short upper | long lower | long upper | body error | time/scan |",
                  "|---|---|---|---|---|---|---|"]
        for method, m in sizer["summary"].items():
            cells = " | ".join(fmt(m["table2"][c], 2)
                               for c in ("short lower", "short upper", "long lower", "long upper"))
            lines.append(f"| {method} | {cells} | {fmt(m['body_error_mm'])} mm | {m['seconds_median']:.0f} s |")
        lines.append("")
    history = os.path.join(HERE, "history.md")
    if os.path.isfile(history):
        with open(history) as handle:
            lines += ["## History and per-machine notes", "", handle.read().rstrip("\n"), ""]
    with open(os.path.join(HERE, "RESULTS.md"), "w") as handle:
        handle.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
