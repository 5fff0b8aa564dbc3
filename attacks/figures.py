"""Pictures of attacked cases like the paper's Fig. 3: PNG (matplotlib) and Rerun.

Colours follow the paper: nominal input blue solid, perturbed input red solid,
prediction under attack red dashed, target cyan dashed; the ground truth grey
and the unattacked prediction blue dashed for reference.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rerun as rr  # noqa: E402

# name -> (RGB, matplotlib line style)
STYLE: dict[str, tuple[tuple[int, int, int], str]] = {
    "nominal": ((31, 119, 180), "-"),
    "perturbed": ((214, 39, 40), "-"),
    "predicted": ((214, 39, 40), "--"),
    "target": ((23, 190, 207), "--"),
    "ground_truth": ((127, 127, 127), ":"),
    "nominal_prediction": ((31, 119, 180), "--"),
}


def case_lines(arrays: dict[str, np.ndarray], i: int) -> dict[str, np.ndarray]:
    """Polylines of case ``i``; futures start at the last observed state they follow."""
    lines = {"nominal": arrays["nominal"][i], "perturbed": arrays["perturbed"][i]}
    for name, anchor in (("predicted", "perturbed"), ("target", "perturbed"),
                         ("ground_truth", "nominal"), ("nominal_prediction", "nominal")):
        lines[name] = np.concatenate([arrays[anchor][i, -1:], arrays[name][i]], 0)
    return lines


def plot_cases(arrays: dict[str, np.ndarray], cases: list[int], out: Path) -> list[Path]:
    """One PNG per case: ``out/case_<i>.png``.

    Args:
        arrays: ``nominal``/``perturbed (N, P, 2)``, ``predicted``/``target``/
            ``ground_truth``/``nominal_prediction (N, F, 2)`` metres, ``J (N,)``.
        cases: indices to draw.
    """
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in cases:
        fig, ax = plt.subplots(figsize=(5, 4), dpi=110)
        for name, line in case_lines(arrays, i).items():
            colour, style = STYLE[name]
            ax.plot(line[:, 0], line[:, 1], style, marker=".", color=np.array(colour) / 255,
                    label=name.replace("_", " "), linewidth=1.5)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"case {i}: J = {arrays['J'][i]:.3f} m")
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        path = out / f"case_{i}.png"
        fig.savefig(path)
        plt.close(fig)
        paths.append(path)
    return paths


def record_cases(arrays: dict[str, np.ndarray], cases: list[int], path: Path) -> Path:
    """A Rerun recording: entity ``cases/<i>/<line>`` (LineStrips2D) per drawn case.

    Rerun stores positions as float32, so each case is logged relative to its own origin
    (its last nominal state, whole metres; named in ``cases/<i>/J``): in world metres
    UTM-like coordinates would keep only 0.5 m of a perturbation of at most 1 m.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    rec = rr.RecordingStream("ta4tp_offline_attack")
    rec.save(str(path))
    for i in cases:
        origin = np.round(arrays["nominal"][i, -1])
        for name, line in case_lines(arrays, i).items():
            colour, _ = STYLE[name]
            rec.log(f"cases/{i}/{name}", rr.LineStrips2D([line - origin], colors=[colour]),
                    static=True)
        rec.log(f"cases/{i}/J", rr.TextDocument(
            f"J = {arrays['J'][i]:.4f} m; positions in metres from ({origin[0]:.0f}, "
            f"{origin[1]:.0f}) m of the world frame"), static=True)
    rec.flush()
    rec.disconnect()
    return path
