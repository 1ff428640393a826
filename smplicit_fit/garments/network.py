"""The SMPLicit-core decoder C(P_beta(p), z_cut, z_style) -> unsigned distance, and the cut encoder f(U).

Architecture as in the original release (weight-normalised linear layers, ReLU): z_style -> 128 -> 128;
point encoding (3K) -> 128 -> 256; z_cut concatenated raw; trunk (128 + 256 + |z_cut|) -> 312 -> 312 ->
256 -> 128 -> 1. The point branch's first layer acts linearly on the K offsets p - v_k, so it equals
A p + c(beta) with A the sum of its 3-column blocks and c(beta) = b - sum_k W_k v_k(beta): c is computed
once per body and each point costs a 3-wide product however large K is (exactly, not approximately).
ReLUs act in place: on CPU the activations' memory traffic, not the products, bounds a batch of points.
The per-point layers see the points as one (B*N, W) matrix: a linear layer on a (B, N, W) input returns a
view of its product, and an in-place ReLU on a view makes autograd copy the whole activation back in the
backward pass (a fifth of a training step's time; the same products, bit for bit).
"""
import torch
from torch import nn
from torch.nn.utils import parametrize
from torch.nn.utils.parametrizations import weight_norm


def _linear(n_in, n_out):
    return weight_norm(nn.Linear(n_in, n_out))


class GarmentDecoder(nn.Module):
    def __init__(self, n_clusters: int, cut_dim: int, style_dim: int, widths=(312, 312, 256, 128)):
        super().__init__()
        self.n_clusters, self.cut_dim, self.style_dim = n_clusters, cut_dim, style_dim
        self.style_net = nn.Sequential(_linear(style_dim, 128), nn.ReLU(True), _linear(128, 128), nn.ReLU(True))
        self.point_in = _linear(3 * n_clusters, 128)
        self.point_out = _linear(128, 256)
        layers, n_in = [], 128 + 256 + cut_dim
        for width in widths:
            layers += [_linear(n_in, width), nn.ReLU(True)]
            n_in = width
        layers.append(_linear(n_in, 1))
        self.trunk = nn.Sequential(*layers)

    def body_bias(self, clusters: torch.Tensor) -> torch.Tensor:
        """c(beta) (B, 128) from the cluster vertices (B, K, 3) of each body (canonical frame, metres)."""
        weight = self.point_in.weight.view(128, self.n_clusters, 3)
        return self.point_in.bias - torch.einsum("okc,bkc->bo", weight, clusters)

    def point_matrix(self) -> torch.Tensor:
        """A (128, 3): the first point layer's response to p itself."""
        return self.point_in.weight.view(128, self.n_clusters, 3).sum(1)

    def forward(self, points: torch.Tensor, bias: torch.Tensor, z_cut: torch.Tensor, z_style: torch.Tensor):
        """Distances (B, N) at points (B, N, 3) for bodies given by `bias` (B, 128) and codes (B, C), (B, S)."""
        return self.from_point_features(self.point_features(points, bias), z_cut, z_style)

    def point_features(self, points: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
        """(B, N, W): the part of the trunk's first layer that the codes do not touch, before its ReLU.

        A fit that keeps the body still computes it once per scan sample and then only the rest per step.
        The first layer always runs in float32, also under bfloat16 autocast: coordinates in bfloat16 would
        be rounded to millimetres."""
        with torch.autocast(points.device.type, enabled=False):
            h = torch.relu_(points.float() @ self.point_matrix().float().T + bias.float()[:, None, :])
        h = torch.relu_(self.point_out(h.flatten(0, -2)))
        return (h @ self._first_layer_columns()[1].T).view(*points.shape[:-1], -1)

    def from_point_features(self, features: torch.Tensor, z_cut: torch.Tensor, z_style: torch.Tensor) -> torch.Tensor:
        """Distances (B, N) from `point_features` and the codes."""
        # The trunk's first layer on [style, h, z_cut]: the code columns are the same for every point of a
        # garment, so they are applied once per garment (exactly what the concatenation computes).
        style_columns, _, cut_columns = self._first_layer_columns()
        per_code = self.style_net(z_style) @ style_columns.T + z_cut @ cut_columns.T + self.trunk[0].bias
        x = torch.relu_(features + per_code[:, None, :])
        return self.trunk[2:](x.flatten(0, -2)).view(x.shape[:-1])

    def fixed_code_layers(self, bias: torch.Tensor, z_cut: torch.Tensor, z_style: torch.Tensor) -> "FixedCodeDecoder":
        """This decoder for one body (`bias` (1, 128)) and one code, as a plain chain of layers.

        Extraction evaluates a few hundred thousand points of one garment. With the body's bias and the
        code's columns folded into the layers' biases, each layer is one addmm and one in-place ReLU; `forward`
        adds the code's part, and the first layer's bias, as passes of their own over the activations."""
        with torch.no_grad():
            style_columns, point_columns, cut_columns = self._first_layer_columns()
            per_code = self.style_net(z_style) @ style_columns.T + z_cut @ cut_columns.T + self.trunk[0].bias
            layers = [(self.point_matrix(), bias), (self.point_out.weight, self.point_out.bias),
                      (point_columns, per_code)]
            layers += [(linear.weight, linear.bias) for linear in self.trunk[2::2]]
            return FixedCodeDecoder([(w.float().contiguous(), b.float().reshape(-1).contiguous()) for w, b in layers])

    def fold_for_evaluation(self) -> "GarmentDecoder":
        """Plain weights instead of weight normalisation, and subnormal weights (|w| < 1.2e-38) set to zero.

        Training leaves a few hundred weights subnormal; a matrix product with one runs several times
        slower on CPUs whose BLAS threads do not treat denormals as zero, yet its share of any sum is far
        below float32 rounding (outputs and gradients bit-identical on the shipped models). Fitting and
        extraction never change the weights, so they need neither the normalisation nor its recomputation."""
        for module in self.modules():
            if parametrize.is_parametrized(module, "weight"):
                parametrize.remove_parametrizations(module, "weight", leave_parametrized=True)
        with torch.no_grad():
            for tensor in self.parameters():
                tensor[tensor.abs() < torch.finfo(tensor.dtype).tiny] = 0.0
        return self

    def _first_layer_columns(self):
        """The trunk's first weight split by its input [style, point features, z_cut]."""
        weight = self.trunk[0].weight
        n_style, n_point = self.style_net[-2].out_features, self.point_out.out_features
        return weight[:, :n_style], weight[:, n_style : n_style + n_point], weight[:, n_style + n_point :]


class FixedCodeDecoder:
    """Distances (N,) at points (N, 3) for the body and code it was made for (`GarmentDecoder.fixed_code_layers`).

    The same products as `GarmentDecoder.forward` at a higher rate (the code's layers folded once).
    Gradients reach the points only (a shell's tightening); fitting, which moves the
    code, uses the decoder itself.

    Evaluated in float32 without gradients (a CPU without bfloat16 hardware), the layers after the first run
    on oneDNN's own tensors (`Tensor.to_mkldnn`, the op `torch.utils.mkldnn.MkldnnLinear` runs): torch's
    float32 products go to MKL, which on AMD CPUs takes a path several times slower than oneDNN's (40 against
    95-190 GFLOP/s on one Zen 4 core, `bench/bench_decoder.py`). The same products, rounded as float32 is."""

    def __init__(self, layers):
        self.layers = layers
        self._onednn_layers = None  # the layers after the first as oneDNN weights, made on first use

    def __call__(self, points: torch.Tensor) -> torch.Tensor:
        (weight, bias), rest = self.layers[0], self.layers[1:]
        with torch.autocast(points.device.type, enabled=False):  # coordinates in float32, as `point_features`
            x = torch.relu_(torch.addmm(bias, points.float(), weight.T))
        if self._by_onednn(points):
            return self._rest_by_onednn(x)
        for k, (weight, bias) in enumerate(rest):
            x = torch.addmm(bias, x, weight.T)
            if k < len(rest) - 1:
                torch.relu_(x)
        return x[:, 0]

    @staticmethod
    def _by_onednn(points: torch.Tensor) -> bool:
        """Float32 evaluation on a CPU with oneDNN, no gradient asked (oneDNN's tensors have no autograd)."""
        return (points.device.type == "cpu" and torch.backends.mkldnn.is_available()
                and not torch.is_autocast_enabled("cpu") and not (torch.is_grad_enabled() and points.requires_grad))

    def _rest_by_onednn(self, x: torch.Tensor) -> torch.Tensor:
        if self._onednn_layers is None:
            self._onednn_layers = [(weight.to_mkldnn(), bias.to_mkldnn()) for weight, bias in self.layers[1:]]
        x = x.to_mkldnn()
        for k, (weight, bias) in enumerate(self._onednn_layers):
            x = torch.ops.aten.mkldnn_linear(x, weight, bias)
            if k < len(self._onednn_layers) - 1:
                torch.relu_(x)
        return x.to_dense()[:, 0]


NORMALISED_CUT_SPREAD = 0.2  # z_cut standard deviation of the trained upper, pants and skirt models: 0.15-0.37


class CutEncoder(nn.Module):
    """f: UV occlusion map (B, 1, 128, 128) -> z_cut (B, C); used in training only (paper Sec. 3.2)."""

    def __init__(self, cut_dim: int, size: int = 128, normalise: bool = False):
        super().__init__()
        channels = [1, 16, 32, 64, 64, 64]
        layers = []
        for a, b in zip(channels[:-1], channels[1:]):
            layers += [nn.Conv2d(a, b, 3, stride=2, padding=1), nn.ReLU()]
        self.conv = nn.Sequential(*layers)
        self.head = nn.Linear(64 * (size // 32) ** 2, cut_dim)
        # A class whose garments differ in a few hundred pixels (shoes: the ankle) starts with codes that
        # differ by 1e-4, drowned by the training noise on z, and the decoder learns to ignore them.
        # Standardised over the images given together (eps far below that 1e-8 variance), they keep the
        # spread the other classes' codes reach by themselves, which the z optimisers' step sizes are
        # made for. The trainer gives it every training image at once. Training-only, as the encoder is.
        self.norm = nn.BatchNorm1d(cut_dim, eps=1e-12, affine=False, track_running_stats=False) if normalise else None

    def forward(self, image):
        z_cut = self.head(self.conv(image).flatten(1))
        return z_cut if self.norm is None else NORMALISED_CUT_SPREAD * self.norm(z_cut)
