"""What every plot of plot_results.py keeps to, so a reader can trust it: one colour per setting
with a legend naming it, legends outside the data, at least two labelled ticks on every axis,
and a description of each figure in plots.json (series, colours, tick labels, legend placement)
that tests/cli/check_plots.py reads back."""
import json
import os

import matplotlib
import matplotlib.pyplot as plt
from matplotlib.ticker import (FixedLocator, FuncFormatter, LogFormatterSciNotation, LogLocator,
                               NullFormatter)

# Keys whose value names itself: the legend shows the value alone (pinhole, curve).
SELF_NAMED = ("impostor.camera", "intersect.method")


def colours(n):
    """n distinct colours: the qualitative tables while they last, then a sampled colour map."""
    if n <= 10:
        return [matplotlib.colormaps["tab10"](i) for i in range(n)]
    if n <= 20:
        return [matplotlib.colormaps["tab20"](i) for i in range(n)]
    return [matplotlib.colormaps["turbo"](i / (n - 1)) for i in range(n)]


def short_keys(keys):
    """A short name per key: its last part, or the whole key where two keys share a last part."""
    last = [k.split(".")[-1] for k in keys]
    return {k: (s if last.count(s) == 1 else k) for k, s in zip(keys, last)}


def value_text(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, (list, dict)):
        return json.dumps(v, separators=(",", ":"))
    return str(v)


def setting_label(setting, keys):
    """The legend's name of a setting (a tuple of values of `keys`, descriptor keys)."""
    names = short_keys(keys)
    parts = [value_text(v) if k in SELF_NAMED else f"{names[k]}={value_text(v)}"
             for k, v in zip(keys, setting) if v is not None]
    return ", ".join(parts) or "all points"


def legend_outside(ax, **kwargs):
    """A legend right of `ax`, outside its data."""
    return ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                     **kwargs)


def labelled(axis):
    """The tick labels `axis` shows: major and minor, inside its view, with text."""
    lo, hi = sorted(axis.get_view_interval())
    ticks = list(zip(axis.get_majorticklocs(), axis.get_majorticklabels()))
    ticks += list(zip(axis.get_minorticklocs(), axis.get_minorticklabels()))
    slack = 1e-9 * (abs(lo) + abs(hi))
    return [t.get_text() for loc, t in ticks
            if lo - slack <= loc <= hi + slack and t.get_visible() and t.get_text().strip()]


def ensure_two_tick_labels(fig):
    """Every axis with at least two labelled ticks: a log axis with one decade label or none
    gets labels at 1, 2 and 5 of each decade, and failing that at its two ends. The figure is
    drawn once per pass, not once per axis: a figure of many panels draws slowly."""
    def short_of_labels():
        return [(ax, axis) for ax in fig.axes if ax.get_visible()
                for axis in (ax.xaxis, ax.yaxis) if len(labelled(axis)) < 2]

    fig.canvas.draw()
    logs = [axis for _, axis in short_of_labels() if axis.get_scale() == "log"]
    for axis in logs:
        axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(LogFormatterSciNotation(labelOnlyBase=False))
        axis.set_minor_formatter(NullFormatter())
    if logs:
        fig.canvas.draw()
    ends = short_of_labels()
    for _, axis in ends:
        lo, hi = axis.get_view_interval()
        axis.set_major_locator(FixedLocator([lo, hi]))
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.3g}"))
        axis.set_minor_formatter(NullFormatter())
    if ends:
        fig.canvas.draw()


def describe(fig, name):
    """What plots.json says of `fig`: per axes its labels, tick label counts, series with their
    colours, and whether its legend lies outside every axes of the figure."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [ax.get_window_extent(renderer) for ax in fig.axes]
    axes = []
    for ax in fig.axes:
        series = [{"label": line.get_label(), "colour": matplotlib.colors.to_hex(line.get_color())}
                  for line in ax.get_lines() if not line.get_label().startswith("_")]
        series += [{"label": c.get_label(),
                    "colour": matplotlib.colors.to_hex(c.get_facecolor()[0])}
                   for c in ax.collections if not c.get_label().startswith("_")]
        legend = ax.get_legend()
        outside = None
        if legend is not None:
            box = legend.get_window_extent(renderer)
            outside = not any(box.overlaps(b) for b in boxes)
        axes.append({"xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                     "xscale": ax.get_xscale(), "yscale": ax.get_yscale(),
                     "title": ax.get_title(), "xtick_labels": labelled(ax.xaxis),
                     "ytick_labels": labelled(ax.yaxis),
                     "series": series, "legend_outside": outside})
    return {"file": name, "axes": axes, "texts": [t.get_text() for t in fig.texts]}


class Figures:
    """The figures written to a folder, described in its plots.json."""

    def __init__(self, folder):
        self.folder = folder
        self.described = []

    def save(self, fig, name, dpi, **extra):
        """Lays out `fig` with every axis labelled twice or more, writes it as folder/name (its
        legends inside the image) and closes it; returns the name."""
        fig.tight_layout()
        ensure_two_tick_labels(fig)
        entry = describe(fig, name)
        entry.update(extra)
        self.described.append(entry)
        fig.savefig(os.path.join(self.folder, name), dpi=dpi, bbox_inches="tight")
        plt.close(fig)
        return name

    def write(self):
        with open(os.path.join(self.folder, "plots.json"), "w") as f:
            json.dump({"figures": self.described}, f, indent=2)
