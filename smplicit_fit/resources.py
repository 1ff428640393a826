"""Where the project's shipped files live: package data inside smplicit_fit, found through importlib.resources so
that a checkout, an editable install and an installed wheel all find the same files."""
from importlib.resources import files

RECIPES = files(__package__) / "recipes"
RECIPES_DIR = str(RECIPES)


def recipe_path(name: str) -> str:
    """Path of a shipped recipe file, e.g. recipe_path('train-upper.toml')."""
    return str(RECIPES / name)
