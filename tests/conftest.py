import numpy as np
import pytest
import torch


@pytest.fixture(scope="session")
def anny_body():
    from smplicit_fit.body import load_body_model

    return load_body_model("anny")


@pytest.fixture(autouse=True)
def _seed():
    torch.manual_seed(0)
    np.random.seed(0)
