"""The measurements of ``10_parallax_further`` (beyond the lab): how far each parallax mode
lands from the ray's true intersection with the relief, and steep parallax against POM.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from tplib.lessons.figure_book import figure_pixels, new_figure
from tplib.i18n import _
from tplib.student.needs import needs
from tplib.parallax.renderer import MODES, default_surface, QuadView, render, shifted_text_coords

#: the parallax modes compared
PARALLAX_MODES = MODES[2:]
#: the grazing view of the comparisons
GRAZING = dict(view=QuadView(camera_pitch=75.0, camera_yaw=20.0, camera_distance=2.2),
               height_scale=0.08)


def _at_pitch(settings: dict, pitch: float) -> dict:
    """``settings`` (render's keywords, its ``view`` among them) with the camera at ``pitch``."""
    return dict(settings, view=replace(settings.get("view") or QuadView(), camera_pitch=pitch))


def mode_errors(mode: str, **view) -> np.ndarray:
    """How far (texels of the 512² map) the texture coordinates ``mode`` reads land from those
    of POM with 256 layers (the ray walked finely to the relief), at every pixel; NaN where
    either discards.

    Parameters
    ----------
    mode : str
        One of :data:`PARALLAX_MODES`.
    **view
        The other arguments of :func:`tplib.parallax.render`.
    """
    truth = shifted_text_coords("pom", **{**view, "layers": 256})
    got = shifted_text_coords(mode, **view)
    return np.hypot(*np.moveaxis(got - truth, -1, 0)) * default_surface().size[0]


def _mean_errors(view) -> dict[str, float]:
    return {m: float(np.nanmean(mode_errors(m, **view))) for m in PARALLAX_MODES}


@needs("q04")  # before it, parallax moves nothing: it looks as accurate as POM
def most_accurate_mode(view=None, size: int = 128) -> str:
    """The mode whose mean :func:`mode_errors` is the smallest, at the grazing view."""
    errors = _mean_errors({**GRAZING, **(view or {}), "size": size})
    return min(errors, key=errors.get)


@needs("q04")
def least_accurate_mode(view=None, size: int = 128) -> str:
    """The mode whose mean :func:`mode_errors` is the largest, at the grazing view."""
    errors = _mean_errors({**GRAZING, **(view or {}), "size": size})
    return max(errors, key=errors.get)


def mode_error_table(view, pitches=(0.0, 45.0, 70.0, 80.0), size: int = 256) -> str:
    """:func:`mode_errors` of every mode, mean and 99th percentile, at each camera pitch."""
    lines = ["pitch   " + "".join(f"{m:>22s}" for m in PARALLAX_MODES)
             + _("   (mean / 99th percentile, texels)")]
    for pitch in pitches:
        cells = []
        for m in PARALLAX_MODES:
            e = mode_errors(m, **_at_pitch(view, pitch), size=size)
            e = e[~np.isnan(e)]
            cells.append(f"{e.mean():10.1f} / {np.percentile(e, 99):6.1f}")
        lines.append(f"{pitch:5.0f}°  " + "".join(f"{c:>22s}" for c in cells))
    return "\n".join(lines)


def discarded_table(view=GRAZING, pitches=(0.0, 45.0, 75.0), size: int = 256) -> str:
    """The share of the quad's pixels each parallax mode discards (its shifted coordinates
    left the texture), against mode ``"normal"``, and the layers steep and POM walk at the
    centre of the picture (``mix(32, 8, viewDir.z)``), at each camera pitch."""
    lines = []
    for pitch in pitches:
        kw = dict(_at_pitch(view, pitch), size=size)
        drawn = (render("normal", **kw)[..., 3] > 0).sum()
        lost = {m: 1 - (render(m, **kw)[..., 3] > 0).sum() / drawn for m in PARALLAX_MODES}
        layers = 32 + (8 - 32) * np.cos(np.radians(pitch))
        lines.append(_("pitch {pitch:4.0f}°  discarded: {lost}   | layers {layers:4.1f}").format(
            pitch=pitch, lost=", ".join(f"{m} {v:5.1%}" for m, v in lost.items()),
            layers=layers))
    return "\n".join(lines)


def mode_error_picture(view=GRAZING, pitch: float = 70.0, size: int = 256) -> np.ndarray:
    """:func:`mode_errors` of every parallax mode at ``pitch``, side by side on one colour
    scale (0 to 32 texels), as an RGB picture."""
    fig = new_figure(figsize=(12, 3.2))
    axes = fig.subplots(1, len(PARALLAX_MODES))
    for ax, m in zip(axes, PARALLAX_MODES):
        shown = ax.imshow(mode_errors(m, **_at_pitch(view, pitch), size=size),
                          cmap="magma", vmin=0, vmax=32)
        ax.set_title(_("{mode}, pitch {pitch:.0f}°").format(mode=m, pitch=pitch))
        ax.axis("off")
    fig.colorbar(shown, ax=axes, label=_("error (texels)"), shrink=0.8)
    return figure_pixels(fig)


@dataclass(frozen=True)
class SteepAgainstPom:
    """The colour difference between steep parallax and POM for each number of layers."""

    layers: tuple
    mean: tuple        # mean |steep − pom| over the pixels both draw (0..255)
    over_16: tuple     # share of those pixels differing by more than 16

    @property
    def shrink(self) -> float:
        """How many times smaller the mean difference is at the most layers than at the
        fewest."""
        return self.mean[0] / self.mean[-1]

    def __str__(self) -> str:
        lines = [_("layers   mean |steep − pom| (0..255)   pixels differing by more than 16")]
        lines += [f"{n:6d}   {m:27.1f}   {o:32.1%}"
                  for n, m, o in zip(self.layers, self.mean, self.over_16)]
        return "\n".join(lines)


@needs("q04")  # before it, neither steep nor POM moves a texel: nothing to compare
def steep_against_pom(view, layers=(8, 16, 32, 64)) -> SteepAgainstPom:
    """Steep parallax and POM drawn with each number of ``layers`` and compared."""
    means, over = [], []
    for n in layers:
        steep, pom = (render(m, layers=n, **view).astype(int) for m in ("steep", "pom"))
        both = (steep[..., 3] > 0) & (pom[..., 3] > 0)
        diff = np.abs(steep - pom)[..., :3].max(axis=-1)[both]
        means.append(float(diff.mean()))
        over.append(float((diff > 16).mean()))
    return SteepAgainstPom(tuple(layers), tuple(means), tuple(over))
