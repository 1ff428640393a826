"""The wardrobe's garment types per class: how often each is drawn, how its parameters are sampled and built."""
from typing import Callable, NamedTuple

import numpy as np

from . import accessories, lower, upper


class GarmentType(NamedTuple):
    cls: str
    name: str
    weight: float  # relative frequency within its class
    sample: Callable  # (type name, rng) -> params dataclass
    build: Callable  # (BodyContext, params, type name) -> Garment
    params_class: type


CATALOG = {
    "upper": [
        GarmentType("upper", "tank", 0.15, upper.sample_params, upper.build, upper.UpperParams),
        GarmentType("upper", "tshirt", 0.3, upper.sample_params, upper.build, upper.UpperParams),
        GarmentType("upper", "longsleeve", 0.25, upper.sample_params, upper.build, upper.UpperParams),
        GarmentType("upper", "hoodie", 0.15, upper.sample_params, upper.build, upper.UpperParams),
        GarmentType("upper", "jacket", 0.15, upper.sample_params, upper.build, upper.UpperParams),
    ],
    "pants": [
        GarmentType("pants", "shorts", 0.35, lower.sample_pants, lower.build_pants, lower.PantsParams),
        GarmentType("pants", "capri", 0.15, lower.sample_pants, lower.build_pants, lower.PantsParams),
        GarmentType("pants", "trousers", 0.5, lower.sample_pants, lower.build_pants, lower.PantsParams),
    ],
    "skirt": [
        GarmentType("skirt", name, 0.25, lower.sample_skirt, lower.build_skirt, lower.SkirtParams)
        for name in ("mini", "midi", "long", "flared")
    ],
    "shoes": [
        GarmentType("shoes", "sneaker", 0.6, accessories.sample_shoe, accessories.build_shoe, accessories.ShoeParams),
        GarmentType("shoes", "boot", 0.4, accessories.sample_shoe, accessories.build_shoe, accessories.ShoeParams),
    ],
    "hair": [
        GarmentType("hair", "short", 0.5, accessories.sample_hair, accessories.build_hair, accessories.HairParams),
        GarmentType("hair", "long", 0.5, accessories.sample_hair, accessories.build_hair, accessories.HairParams),
    ],
}


REGION_BOX = {
    "upper": upper.region_box,
    "pants": lower.region_box,
    "skirt": lower.region_box,
    "shoes": accessories.shoe_box,
    "hair": accessories.hair_box,
}


def region_box(ctx, cls: str):
    """(lo, hi): where any garment of the class can be on this body; distance samples are drawn in it."""
    return REGION_BOX[cls](ctx)


def garment_type(cls: str, name: str) -> GarmentType:
    for entry in CATALOG[cls]:
        if entry.name == name:
            return entry
    raise KeyError(f"no garment type {name!r} in class {cls!r}")


def draw_type(cls: str, rng: np.random.Generator) -> GarmentType:
    entries = CATALOG[cls]
    weights = np.array([e.weight for e in entries])
    return entries[int(rng.choice(len(entries), p=weights / weights.sum()))]


def sample_garment(ctx, cls: str, rng: np.random.Generator, type_name: str | None = None):
    """Draw a type (unless given) and its parameters, and build the garment on the body."""
    entry = garment_type(cls, type_name) if type_name else draw_type(cls, rng)
    params = entry.sample(entry.name, rng)
    return entry.build(ctx, params, entry.name)


def build_from_params(ctx, cls: str, type_name: str, params: dict):
    """Rebuild a garment from its recorded parameter vector."""
    entry = garment_type(cls, type_name)
    return entry.build(ctx, entry.params_class(**params), type_name)
