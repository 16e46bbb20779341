"""A Python program that set a locale with a decimal comma
(locale.setlocale(locale.LC_ALL, "de_DE.UTF-8")) flies and runs campaigns
as one in the C locale does: the same files, byte for byte, and its own
locale again after each call.  The locale is NUTATE_TEST_LOCALE, else the
first of a few that is installed; without one the tests are skipped,
unless NUTATE_TEST_LOCALE names it (CI installs it)."""
import locale
import logging
import os
import re

import pytest

import nutate


def comma_locale():
    named = os.environ.get("NUTATE_TEST_LOCALE")
    for name in [named] if named else ["de_DE.UTF-8", "fr_FR.UTF-8"]:
        try:
            locale.setlocale(locale.LC_ALL, name)
            if locale.localeconv()["decimal_point"] == ",":
                return name
        except locale.Error:
            pass
        finally:
            locale.setlocale(locale.LC_ALL, "C")
    if named:
        pytest.fail("NUTATE_TEST_LOCALE=%s: no such locale with a decimal "
                    "comma" % named)
    pytest.skip("no locale with a decimal comma is installed")


@pytest.fixture
def in_comma_locale():
    name = comma_locale()
    locale.setlocale(locale.LC_ALL, name)
    yield name
    locale.setlocale(locale.LC_ALL, "C")


def read(path):
    """The file's bytes without the lines two equal runs differ in."""
    with open(path, "rb") as f:
        return re.sub(rb"\n(date|wall_time|cpu_time) = [^\n]*", b"", f.read())


def test_run_writes_what_it_writes_in_the_c_locale(steep_low, tmp_path):
    comma = comma_locale()
    a = nutate.run(steep_low, output=str(tmp_path / "c"))
    locale.setlocale(locale.LC_ALL, comma)
    try:
        # an override read in that locale too: the config's own step
        b = nutate.run(steep_low, {"policy.step": "0.0625 s"},
                       output=str(tmp_path / "comma"))
        assert locale.format_string("%.1f", 1.5) == "1,5"
    finally:
        locale.setlocale(locale.LC_ALL, "C")
    assert b.impact.time == a.impact.time
    for name in ("trajectory.csv", "summary.ini"):
        x = read(tmp_path / "c" / name)
        y = read(tmp_path / "comma" / name)
        if name == "summary.ini":  # the override is the one difference
            y = y.replace(b"\noverride_1 = policy.step=0.0625 s", b"")
            y = y.replace(b"override_2 = ", b"override_1 = ")
        assert x == y, name


def test_mc_writes_what_it_writes_in_the_c_locale(config, in_comma_locale,
                                                  program, tmp_path):
    cfg = config("mc/steep-low.ini")
    d = str(tmp_path / "program")
    rc, out, err = program("mc", cfg, "-n", "20", "-j", "1", "-o", d,
                           "--no-plot")
    assert rc == 0, err
    c = nutate.mc(cfg, runs=20, output=str(tmp_path / "python"))
    assert c.returncode == 0
    assert locale.format_string("%.1f", 1.5) == "1,5"
    for name in ("mc.csv", "mc-summary.ini", "footprint.dat"):
        assert read(os.path.join(tmp_path, "python", name)) == \
            read(os.path.join(d, name)), name


def test_calls_read_and_write_points_in_that_locale(steep_low, tmp_path,
                                                    in_comma_locale):
    """The overrides as text and as numbers, the units, a plugin file
    opened by its path, and a log handler that calls the package again:
    what the C locale gives, and the program's locale after each."""
    model = nutate.Model(steep_low)
    as_text = model.fly({"policy.step": "0.0625 s"})
    as_number = model.fly({"policy.step": 0.0625})
    assert as_text.impact.time == as_number.impact.time
    assert nutate.quantity("1.5 ft", "m") == 1.5 * 0.3048
    assert nutate.unit_factor("ft", "m") == 0.3048
    # a file no search path holds: opened and checked by this call
    path = os.path.join(os.environ["NUTATE_TEST_PLUGINS"], "valid",
                        "guarded_atmo.so")
    (guarded,) = nutate.plugin_file(path)
    assert dict((p.key, p.default) for p in guarded.params)["density0"] == \
        "2.5033163e-6 slug/ft^3"
    assert nutate.describe(path).name == "guarded-atmo"
    assert nutate.describe("thesis-cone").params[0].default == "100000 ft"

    seen = []

    class Again(logging.Handler):
        def emit(self, record):
            seen.append((locale.format_string("%.1f", 1.5),
                         nutate.quantity("1.5 ft", "m"), record.getMessage()))

    handler = Again()
    logger = logging.getLogger("nutate")
    logger.addHandler(handler)
    level = logger.level
    logger.setLevel(logging.INFO)
    try:
        dive = nutate.Model(os.path.join(os.path.dirname(steep_low), "..",
                                         "formulations",
                                         "angular-momentum-steep-low.ini"))
        dive.fly({"initial.flight_path_angle": "-90 deg"})
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
    assert seen
    for number, feet, message in seen:
        assert number == "1,5"
        assert feet == 1.5 * 0.3048
        assert re.search(r"\d\.\d", message), message
    assert locale.format_string("%.1f", 1.5) == "1,5"
