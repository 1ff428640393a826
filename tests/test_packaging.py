"""What an install from the built wheel or sdist holds: the package, its cli, recipes and weights, and enough of them
to fit a scan from outside the checkout (where nothing of the checkout can be imported or read by accident)."""
import ast
import configparser
import importlib.metadata
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import zipfile
from pathlib import Path

import pytest

import smplicit_fit

ROOT = Path(__file__).resolve().parent.parent
BUILD_FILES = ("setup.cfg", "pyproject.toml", "MANIFEST.in", "README.md")  # what setup.cfg reads besides the packages
# Modules of Blender's own Python: avatar/blender_check.py runs inside Blender (`blender -b --python`), never here.
BLENDER_OWN = ("bpy", "mathutils")
SHORTER = {"iterations": 2, "evaluations": 6, "starts": 2}  # the short recipe's caps on each stage's work


def _setup_cfg():
    config = configparser.ConfigParser()
    config.read(ROOT / "setup.cfg")
    return config


def _module_folders(folder: Path, package: str) -> set:
    """Dotted names of `folder` and of every folder below it that holds a module."""
    names = set()
    for path in folder.rglob("*.py"):
        parts = path.parent.relative_to(folder).parts
        if "__pycache__" not in parts:
            names.add(".".join((package, *parts)))
    return names


def test_every_folder_of_modules_is_a_listed_package():
    """setup.cfg lists its packages by hand (find: cannot map cli/ under smplicit_fit): a new folder of modules
    left out of the list would be missing from the wheel, and fits from a checkout would never show it."""
    options = _setup_cfg()["options"]
    listed = set(options["packages"].split())
    mapping = dict(line.replace(" ", "").split("=") for line in options["package_dir"].strip().splitlines())
    assert mapping == {"smplicit_fit.cli": "cli"}
    found = _module_folders(ROOT / "smplicit_fit", "smplicit_fit") | _module_folders(ROOT / "cli", "smplicit_fit.cli")
    assert listed == found, f"setup.cfg packages: add {sorted(found - listed)}, remove {sorted(listed - found)}"


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def test_every_imported_package_is_declared():
    """Each third-party module imported anywhere in smplicit_fit/ or cli/ (at the top or inside a function) comes
    from a distribution that install_requires or an extra names: an undeclared one breaks a fresh install only."""
    config = _setup_cfg()
    lines = config["options"]["install_requires"].strip().splitlines()
    lines += [line for extra in config["options.extras_require"].values() for line in extra.strip().splitlines()]
    declared = {_canonical(re.split(r"[<>=!~;\[ ]", line.strip(), maxsplit=1)[0])
                for line in lines if line.strip() and not line.strip().startswith("#")}
    imported = {}
    for path in [*(ROOT / "smplicit_fit").rglob("*.py"), *(ROOT / "cli").rglob("*.py")]:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module]
            else:
                continue
            for name in names:
                imported.setdefault(name.split(".")[0], path.relative_to(ROOT))
    providers = importlib.metadata.packages_distributions()
    undeclared = {module: str(where) for module, where in imported.items()
                  if module not in sys.stdlib_module_names and module not in ("smplicit_fit", *BLENDER_OWN)
                  and not {_canonical(d) for d in providers.get(module, [module])} & declared}
    assert not undeclared, f"imported but not in setup.cfg install_requires or an extra: {undeclared}"


def _run(command, **kwargs):
    result = subprocess.run([str(part) for part in command], capture_output=True, text=True, timeout=600, **kwargs)
    assert result.returncode == 0, f"{command}\n{result.stdout}\n{result.stderr}"
    return result


def _environment():
    """This environment without anything that would put the checkout or a user's packages on the path."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    return dict(env, PYTHONNOUSERSITE="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1")


def _copy_build_inputs(destination: Path) -> Path:
    """The files a build reads, copied: a build in the checkout would reuse its build/ folder, whose stale modules
    (moved or deleted since) setuptools packs into the wheel as well."""
    destination.mkdir()
    for name in BUILD_FILES:
        shutil.copy2(ROOT / name, destination / name)
    for folder in ("smplicit_fit", "cli", "examples"):
        shutil.copytree(ROOT / folder, destination / folder, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return destination


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)  # Python's inf, nan, 1e-05 are TOML's too
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"no TOML writer for {type(value).__name__}")


def _toml_key(key) -> str:
    return key if re.fullmatch(r"[A-Za-z0-9_-]+", key) else _toml_value(str(key))


def _write_toml(path: Path, document: dict) -> None:
    """A TOML file of `document` (top-level keys, each value inline), checked by reading it back."""
    text = "".join(f"{_toml_key(key)} = {_toml_value(value)}\n" for key, value in document.items())
    assert tomllib.loads(text) == document
    path.write_text(text)


def _shortened(value):
    """The recipe with every stage's iterations, evaluations and starts capped, whatever the stage's kind."""
    if isinstance(value, dict):
        return {k: min(v, SHORTER[k]) if k in SHORTER and isinstance(v, int) else _shortened(v)
                for k, v in value.items()}
    if isinstance(value, list):
        return [_shortened(v) for v in value]
    return value


@pytest.mark.slow
def test_the_wheel_fits_a_scan_from_outside_the_checkout(tmp_path):
    wheels = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", wheels,
          _copy_build_inputs(tmp_path / "source")], env=_environment())
    (wheel,) = wheels.glob("smplicit_fit-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        tops = {name.split("/")[0] for name in archive.namelist()}
    assert tops == {"smplicit_fit", f"smplicit_fit-{smplicit_fit.__version__}.dist-info"}  # no top-level cli

    # A scratch venv that reuses the dependencies installed here, through a .pth file naming the folders of this
    # environment's import path. Plain path lines do not run the .pth files inside those folders, so this checkout's
    # editable finder (__editable__*smplicit_fit*) is never installed there and cannot shadow the wheel; a folder
    # that holds a smplicit_fit of its own (the checkout, for an older style of editable install) is left out.
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", venv], env=_environment())
    python = venv / "bin" / "python"
    site = Path(_run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip())
    here = json.loads(_run([sys.executable, "-I", "-c", "import json, sys; print(json.dumps(sys.path))"]).stdout)
    here = [path for path in here if os.path.isdir(path) and not os.path.exists(os.path.join(path, "smplicit_fit"))]
    (site / "outer-environment.pth").write_text("".join(f"{path}\n" for path in here))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = _environment()
    # --ignore-installed: pip must not treat this environment's editable smplicit-fit as one to replace.
    _run([python, "-m", "pip", "install", "-q", "--no-deps", "--ignore-installed", wheel], cwd=elsewhere, env=env)
    assert not (site / "cli").exists()
    command = venv / "bin" / "smplicit-fit"

    version = _run([command, "--version"], cwd=elsewhere, env=env)
    assert version.stdout.strip() == f"smplicit-fit {smplicit_fit.__version__}"
    assert "fit" in _run([command, "--help"], cwd=elsewhere, env=env).stdout
    where = _run([python, "-c", "import smplicit_fit, smplicit_fit.cli.main\n"
                  "from smplicit_fit.resources import recipe_path\n"
                  "print(smplicit_fit.__file__, smplicit_fit.cli.main.__file__, recipe_path('scan-fast.toml'),\n"
                  "      sep='\\n')"], cwd=elsewhere, env=env).stdout.splitlines()
    for path in where:
        assert Path(path).resolve().is_relative_to(site.resolve()), where

    with open(where[2], "rb") as handle:
        recipe = tomllib.load(handle)
    short = _shortened(recipe)
    assert short != recipe
    _write_toml(tmp_path / "short.toml", short)
    shutil.copy(ROOT / "examples" / "scan.ply", tmp_path / "scan.ply")
    fit = _run([command, tmp_path / "scan.ply", "--out", tmp_path / "outfit", "--recipe", tmp_path / "short.toml"],
               cwd=elsewhere, env=env)
    assert (tmp_path / "outfit" / "outfit.json").is_file(), fit.stderr
    assert "\r" not in fit.stderr  # stderr is a pipe here: one line per stage, no bars


@pytest.mark.slow
def test_the_sdist_holds_what_a_build_needs(tmp_path):
    source = _copy_build_inputs(tmp_path / "source")
    _run([sys.executable, "-c", f"from setuptools import build_meta; build_meta.build_sdist({str(tmp_path)!r})"],
         cwd=source, env=_environment())
    (sdist,) = tmp_path.glob("smplicit_fit-*.tar.gz")
    with tarfile.open(sdist) as archive:
        names = {name.split("/", 1)[1] for name in archive.getnames() if "/" in name}
    wanted = {*BUILD_FILES, "examples/scan.ply", "cli/main.py", "smplicit_fit/__init__.py"}
    wanted |= {str(p.relative_to(ROOT)) for p in (ROOT / "smplicit_fit" / "recipes").glob("*.toml")}
    wanted |= {str(p.relative_to(ROOT)) for p in (ROOT / "smplicit_fit" / "garments" / "weights").glob("*.pt")}
    assert wanted <= names, sorted(wanted - names)
    # and a wheel built from the sdist alone (as pip does from an index) holds every module and data file
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", tmp_path / "wheels",
          sdist], cwd=tmp_path, env=_environment())
    (wheel,) = (tmp_path / "wheels").glob("smplicit_fit-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        packed = set(archive.namelist())
    expected = {f"smplicit_fit/cli/{p.name}" for p in (ROOT / "cli").glob("*.py")}
    expected |= {str(p.relative_to(ROOT)) for p in (ROOT / "smplicit_fit").rglob("*") if p.is_file()
                 and "__pycache__" not in p.parts and p.suffix in (".py", ".toml", ".pt", ".json", ".js")}
    assert expected <= packed, sorted(expected - packed)
