"""Stage 5's picture: base vs specialized success on the held-out objects (both settings, both profiles) as bars,
beside a rendered grasp of the specialized weights that passed."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from ..evaluation import PROFILES


def passing_grasp(cells: dict, objects: list[str], settings: tuple[str, ...]):
    """(object id, scale, grasp dict, caption) of the first specialized proposal that passed robust (else paper),
    node setting first; None when none passed."""
    order = [s for s in ('node', 'pure') if s in settings]
    for profile in ('robust', 'paper'):
        for s in order:
            for o in objects:
                cell = cells.get(f'specialized|{s}|{o}')
                if cell:
                    for g, ok in zip(cell['grasps'], cell[profile]):
                        if ok:
                            return o, cell['scale'], g, f'{s} setting, passed {profile}'
    return None


def render_passing(hand, cells: dict, objects: list[str], settings: tuple[str, ...], path: Path) -> str | None:
    """Render `passing_grasp` to `path` (pybullet TinyRenderer); its caption, or None when there is none."""
    from ..physics import GraspCandidate
    from ..physics.render_grasp import render_grasp
    from ..synthesis.catalog import scaled_mesh

    found = passing_grasp(cells, objects, settings)
    if found is None:
        return None
    object_id, scale, g, caption = found
    cand = GraspCandidate(np.asarray(g['position']), np.asarray(g['quaternion']), np.asarray(g['joints']))
    render_grasp(hand, scaled_mesh(object_id, scale), cand, path, height=360)  # the surface alone: no collision shape
    return f'{object_id}: {caption}'


def plot_report(summary: dict, title: str, out: Path, hand=None, cells: dict | None = None) -> Path:
    """Bars of base vs specialized success (% of proposals) per setting and profile; a rendered grasp beside them
    when `hand` and `cells` are given and one passed."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    rows, settings = summary['rows'], tuple(dict.fromkeys(r['setting'] for r in summary['rows'].values()))
    image, caption = None, None
    if hand is not None and cells:
        with tempfile.TemporaryDirectory(prefix='unimorph_report_') as tmp:
            png = Path(tmp) / 'grasp.png'
            caption = render_passing(hand, cells, summary['objects'], settings, png)
            if caption is not None:
                image = plt.imread(png)
    fig, axes = plt.subplots(1, 2 if image is not None else 1, figsize=(12 if image is not None else 6.5, 4.2),
                             gridspec_kw={'width_ratios': [1, 1.2]} if image is not None else None)
    ax = axes[0] if image is not None else axes
    groups = [(s, p) for s in settings for p in PROFILES]
    x = np.arange(len(groups))
    for j, (w, colour) in enumerate((('base', 'C7'), ('specialized', 'C0'))):
        vals = [100 * rows[f'{w}|{s}'][f'{p}_rate'] for s, p in groups]
        counts = [rows[f'{w}|{s}'][p] for s, p in groups]
        bars = ax.bar(x + (j - 0.5) * 0.38, vals, 0.38, label=f'{w} weights', color=colour)
        for b, n in zip(bars, counts):
            ax.text(b.get_x() + b.get_width() / 2, b.get_height() + 0.5, str(n), ha='center', va='bottom', fontsize=8)
    ax.set_xticks(x, [f'{s}' + (' (wins)' if summary['wins'].get(s) else '') + f'\n{p}' for s, p in groups])
    n = rows[f'base|{settings[0]}']['proposed']
    ax.set_ylabel(f'verified / proposed (%), {n} proposals each')
    ax.set_title(f'{title}\nheld-out objects: {len(summary["objects"])}', fontsize=10)
    ax.legend(fontsize=8)
    if image is not None:
        axes[1].imshow(image)
        axes[1].set_axis_off()
        axes[1].set_title(f'specialized weights, {caption}', fontsize=9)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
