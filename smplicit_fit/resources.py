"""Where the project's shipped files live (recipes next to the package in a checkout or an editable install)."""
import os

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
RECIPES_DIR = os.path.join(os.path.dirname(PACKAGE_DIR), "recipes")


def recipe_path(name: str) -> str:
    """Path of a shipped recipe file, e.g. recipe_path('train-upper.toml')."""
    return os.path.join(RECIPES_DIR, name)
