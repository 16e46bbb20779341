"""Flight.plot() with matplotlib's Agg backend, and the package without
matplotlib at all."""
import os
import subprocess
import sys
import textwrap

import pytest

import nutate


def test_plot(steep_low, tmp_path):
    pytest.importorskip("matplotlib")
    f = nutate.run(steep_low, every_step=True)
    path = tmp_path / "quick.png"
    fig = f.plot(path=str(path))
    assert path.stat().st_size > 10000
    with open(path, "rb") as png:
        assert png.read(8) == b"\x89PNG\r\n\x1a\n"
    axes = fig.get_axes()
    assert len(axes) == 6
    labels = [a.get_ylabel() for a in axes]
    assert labels == ["altitude [ft]", "speed [ft/s]", "Mach [1]",
                      "dynamic pressure [lbf/ft^2]", "angle of attack [deg]",
                      "body rates [rad/s]"]
    assert len(axes[5].get_lines()) >= 3
    # Off screen, without pyplot, and an SVG by its extension.
    fig = f.plot(path=str(tmp_path / "quick.svg"), show=False, title="t")
    assert fig._suptitle.get_text() == "t"
    assert (tmp_path / "quick.svg").read_text().startswith("<?xml")
    with pytest.raises(ValueError):
        nutate.run(steep_low, trajectory=False).plot()


def test_without_matplotlib(steep_low):
    """matplotlib made unimportable: the package imports and flies, and
    plot() says what it needs."""
    code = textwrap.dedent("""
        import sys
        sys.modules["matplotlib"] = None
        import nutate
        f = nutate.run(%r)
        assert f.completed and len(f.trajectory) > 10
        try:
            f.plot()
        except ImportError as e:
            assert "matplotlib" in str(e)
            print("ok")
    """ % steep_low)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True,
                         text=True, env=os.environ, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_plot_names_the_columns_it_needs(steep_low):
    """A trajectory of chosen columns without those of the panels: the
    error names every column missing, before anything is drawn."""
    f = nutate.run(steep_low, {"output.columns": "time altitude mach"})
    with pytest.raises(ValueError, match="needs the trajectory columns "
                       "time altitude speed .*leave out speed "
                       "dynamic_pressure angle_of_attack omega1"):
        f.plot(show=False)
