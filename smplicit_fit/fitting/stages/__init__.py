"""One module per stage kind, each with one entry point `run(fit: FitRun, stage) -> FitRun`; RUNNERS maps
a recipe stage's `kind` to it."""
from . import body, choose, extract, garments, hair, layering, placement, relabel, segment

RUNNERS = {
    "placement": placement.run,
    "body": body.run,
    "segment": segment.run,
    "hair": hair.run,
    "choose": choose.run,
    "garments": garments.run,
    "relabel": relabel.run,
    "extract": extract.run,
    "layering": layering.run,
}
