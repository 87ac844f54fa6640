"""What the Python benchmarks share: bench/render_bench loaded as a module
(its process runner, --stats parser, Aqsis runner and machine report), and
the log-log axes their charts use."""
import importlib.machinery
import importlib.util
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_render_bench():
    path = os.path.join(ROOT, "bench", "render_bench")
    loader = importlib.machinery.SourceFileLoader("render_bench", path)
    spec = importlib.util.spec_from_loader("render_bench", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def log_axes(ax):
    """Both axes logarithmic, plain numbers at 1, 2 and 5 of each decade: the default labels
    every minor tick when the points span less than a decade, and they overlap."""
    import matplotlib.ticker
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
