"""avatar.glb through its real consumers: the Khronos glTF validator (node) and Blender's glTF importer.

Both are outside programs (scripts/ensure-test-tools.sh installs them); `validator_available()` and
`blender_available()` say why one cannot run (None when it can), for tests to skip with that reason.

    validate_glb(data)               the validator's report on GLB bytes: numErrors, numWarnings, messages, ...
    blender_check(path, bone=...)    Blender's import of a GLB file: armature, bones, per mesh its vertex groups
                                     and weights, and the evaluated vertices before and after posing one bone
"""
import json
import os
import shutil
import subprocess
import tempfile
from importlib.resources import files

import numpy as np

VALIDATOR_VERSION = "2.0.0-dev.3.10"
# Where scripts/ensure-test-tools.sh installs the validator in a checkout; GLTF_VALIDATOR names another package
# folder (the one holding its package.json).
_REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_VALIDATOR_DEFAULT = os.path.join(_REPO, ".tools", "gltf-validator", "node_modules", "gltf-validator")
_INSTALL_HINT = "run scripts/ensure-test-tools.sh"

# Reads GLB bytes on stdin, prints the validator's report as JSON on stdout. Offline: a GLB holds its buffers,
# and any external URI is refused rather than fetched.
_VALIDATE_JS = r"""
const validator = require(process.argv[1]);
const chunks = [];
process.stdin.on("data", (c) => chunks.push(c));
process.stdin.on("end", () => {
  validator.validateBytes(new Uint8Array(Buffer.concat(chunks)), {
    uri: "avatar.glb", format: "glb", maxIssues: Number(process.argv[2]),
    externalResourceFunction: (uri) => Promise.reject("external resource " + uri + " refused: offline"),
  }).then((report) => process.stdout.write(JSON.stringify(report)),
          (error) => { process.stderr.write(String(error) + "\n"); process.exit(2); });
});
"""


class ConsumerError(RuntimeError):
    """A consumer program is missing or failed; the message says which, why, and the tail of its stderr."""


def _validator_package() -> str:
    return os.environ.get("GLTF_VALIDATOR", _VALIDATOR_DEFAULT)


def validator_available() -> str | None:
    """Why validate_glb cannot run here (None when it can)."""
    if shutil.which("node") is None:
        return f"node is not installed ({_INSTALL_HINT}, or apt-get install nodejs)"
    if not os.path.isfile(os.path.join(_validator_package(), "package.json")):
        return f"gltf-validator {VALIDATOR_VERSION} is not installed at {_validator_package()} ({_INSTALL_HINT})"
    return None


def validate_glb(data: bytes, max_issues: int = 200, timeout_s: float = 120.0) -> dict:
    """The Khronos validator's verdict on a GLB file's bytes.

    Returns {"numErrors", "numWarnings", "numInfos", "numHints": int, "messages": [{"code", "message",
    "severity" (0 error, 1 warning, 2 info, 3 hint), "pointer"}], "truncated": bool, "info": the validator's
    summary of the asset (counts of animations, materials, vertices, extensions used), "validatorVersion"}.
    Raises ConsumerError when node or the validator is missing, or when the validator could not read the bytes.
    """
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise ValueError(f"validate_glb takes the GLB file's bytes, got {type(data).__name__}")
    missing = validator_available()
    if missing:
        raise ConsumerError(f"cannot validate: {missing}")
    command = ["node", "-e", _VALIDATE_JS, _validator_package(), str(int(max_issues))]
    done = _run(command, "gltf-validator", timeout_s, stdin=bytes(data))
    report = json.loads(done.stdout)
    return {**report["issues"], "info": report.get("info", {}), "validatorVersion": report.get("validatorVersion")}


def blender_available() -> str | None:
    """Why blender_check cannot run here (None when it can)."""
    if shutil.which("blender") is None:
        return f"blender is not installed ({_INSTALL_HINT}, or apt-get install blender python3-numpy)"
    return None


def blender_check(glb_path: str, bone: str | None = None, angle_deg: float = 90.0, axis: str = "X",
                  frames=(), timeout_s: float = 300.0) -> dict:
    """Blender's import of a GLB file, and what posing one bone does to its meshes.

    Runs blender_check.py (beside this module) in `blender -b`: see its docstring for the report. Returns the
    parsed report with, per mesh, numpy arrays added: (V, 3) evaluated world positions in the glTF frame (metres,
    +Y up) as Blender opens the file ("imported": the first clip on frame 1), "frames" {frame: (V, 3)} the clip
    on each of `frames` (glTF time t is frame t * report["fps"]), in the bind pose ("rest") and, when bone is
    given, in the bind pose with bone rotated by angle_deg about its own local axis ("posed"; "X", "Y" or "Z" of
    Blender's bone frame, Y along the bone) and "moving_weight" (V,), each vertex's weight on that bone and its
    descendants; and "triangles" (T, 3).
    Raises ConsumerError when Blender is missing or the import fails (with the tail of Blender's output).
    """
    if not os.path.isfile(glb_path):
        raise ValueError(f"no GLB file at {glb_path}")
    if axis not in ("X", "Y", "Z"):
        raise ValueError(f"axis must be 'X', 'Y' or 'Z', got {axis!r}")
    missing = blender_available()
    if missing:
        raise ConsumerError(f"cannot run Blender: {missing}")
    script = str(files(__package__) / "blender_check.py")
    with tempfile.TemporaryDirectory(prefix="blender-check-") as work:
        out = os.path.join(work, "report.json")
        command = ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", script, "--",
                   "--glb", os.path.abspath(glb_path), "--out", out, "--angle-deg", repr(float(angle_deg)),
                   "--axis", axis]
        if bone is not None:
            command += ["--bone", bone]
        if len(frames):
            command += ["--frames", *(str(int(f)) for f in frames)]
        done = _run(command, "blender", timeout_s)
        if not os.path.isfile(out):
            raise ConsumerError(f"blender wrote no report for {glb_path}:\n{_tail(done.stdout + done.stderr)}")
        with open(out) as handle:
            report = json.load(handle)
        with np.load(report.pop("positions")) as arrays:
            for name, entry in report["meshes"].items():
                for key in ("imported", "rest", "posed", "triangles", "moving_weight"):
                    if f"{name}/{key}" in arrays:
                        entry[key] = arrays[f"{name}/{key}"]
                entry["frames"] = {int(f): arrays[f"{name}/frame_{int(f)}"] for f in frames}
    return report


def _run(command, program, timeout_s, stdin=None):
    # Keep the caller's Python packages (a virtualenv's numpy) out of Blender's own Python.
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["PYTHONNOUSERSITE"] = "1"
    try:
        done = subprocess.run(command, input=stdin, capture_output=True, timeout=timeout_s, env=env)
    except subprocess.TimeoutExpired as error:
        output = (error.stdout or b"") + (error.stderr or b"")
        raise ConsumerError(f"{program} took longer than {timeout_s:.0f} s:\n{_tail(output)}") from None
    if done.returncode != 0:
        raise ConsumerError(f"{program} failed (exit {done.returncode}):\n{_tail(done.stdout + done.stderr)}")
    return done


def _tail(output, lines=30) -> str:
    text = output.decode("utf-8", "replace") if isinstance(output, bytes) else output
    return "\n".join(text.rstrip().splitlines()[-lines:])
