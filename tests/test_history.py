"""`rotframe history`: every record's predictions are the ordinary commands' output, and
the table, JSON, CSV and pictures work for every entry (the data file itself is checked
in test_history_data.py)."""

import csv
import io
import json

import pytest
from typer.testing import CliRunner

from rotframe.cli.app import app
from rotframe.experiments import experiments

runner = CliRunner()
IDS = [record["id"] for record in experiments()]


def records(*args):
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.stderr
    return [json.loads(line) for line in result.stdout.splitlines()]


def test_reich_equals_the_fall_command():
    [reich] = records("history", "reich")
    [fall] = records("fall", "--height", "158.5", "--lat", "50°53'12.5\"N")
    for key in ("east_first_m", "east_exact_m", "east_sphere_m", "south_second_m", "south_exact_m", "south_sphere_m",
                "south_second_sphere_m", "latitude_deg", "height_m"):
        assert reich[key] == fall[key], key
    assert reich["measured_east_m"] == 0.0284 and reich["theory_east_m"] == 0.0275
    assert reich["east_residual_m"] == pytest.approx(0.0284 - fall["east_sphere_m"], rel=1e-12)
    assert reich["south_ratio"] > 100  # the lesson: measured southward drifts are not the Coriolis force


@pytest.mark.parametrize("name", IDS)
def test_every_record_equals_its_ordinary_command(name):
    [record] = records("history", name)
    source = next(r for r in experiments() if r["id"] == name)
    if source["kind"] == "fall":
        [ours] = records("fall", "--height", source["height"], "--lat", source["latitude"])
        for key in ("east_first_m", "east_exact_m", "east_sphere_m", "south_exact_m", "south_sphere_m"):
            assert record[key] == ours[key], key
    else:
        [ours] = records("foucault", "--length", source["length"], "--lat", source["latitude"])
        assert record["period_h"] == ours["precession_period_h"]
        assert record["swing_period_s"] == ours["swing_period_s"]
        assert record["period_solar_day_h"] == pytest.approx(ours["precession_period_solar_day_h"], rel=1e-12, abs=0) \
            if ours["precession_period_solar_day_h"] is not None else record["period_solar_day_h"] is None


@pytest.mark.parametrize("name", IDS)
@pytest.mark.parametrize("fmt", ["table", "csv", "plain", "plot"])
def test_every_entry_in_every_format(name, fmt):
    args = ["history", name] + ([] if fmt == "table" else [f"--{fmt}"])
    result = runner.invoke(app, args)
    assert result.exit_code == 0, (result.stderr, result.exception)
    if fmt == "csv":
        assert len(list(csv.DictReader(io.StringIO(result.stdout)))) == 1
    if fmt == "table":
        assert next(r for r in experiments() if r["id"] == name)["name"] in result.stdout


def test_the_list_and_its_picture(tmp_path):
    rows = records("history")
    assert [r["id"] for r in rows] == IDS
    result = runner.invoke(app, ["history", "--save", str(tmp_path / "h.png")])
    assert result.exit_code == 0 and (tmp_path / "h.png").read_bytes()[:4] == b"\x89PNG"


def test_the_un_pendulum_is_published_with_a_24_hour_day():
    [un] = records("history", "un")
    assert un["published_period_h"] == 36.75
    assert abs(un["published_period_h"] - un["period_solar_day_h"]) < abs(un["published_period_h"] - un["period_h"])
    assert abs(un["period_difference_h"]) < 0.05  # compared with the 24 h day its figure was made with


def test_the_pictures_put_measurements_against_the_models():
    from rotframe.commands.history import history_figure

    figure = history_figure(None)
    falls, souths, pendulums = figure.panels
    assert len([s for s in falls.series if s.kind in ("points", "errorbar")]) == 5
    assert "÷ cos λ" in falls.ylabel and "(h)" in pendulums.ylabel
    reich = history_figure("reich")
    assert len(reich.panels) == 2 and not any(s.kind == "highlight" for s in figure.panels[0].series)
    for panel in reich.panels:  # the chosen experiment is ringed, and says so, in both of its panels
        (ring,) = [s for s in panel.series if s.kind == "highlight"]
        (point,) = [s for s in panel.series if "(this experiment)" in s.label]
        assert point.label.startswith("Reich 1831") and (ring.x, ring.y) == (point.x, point.y)
    pantheon = history_figure("pantheon")
    assert [p.title for p in pantheon.panels] == ["Foucault pendulums: one turn of the swing plane"]
    assert any(s.kind == "highlight" for s in pantheon.panels[0].series)


def test_the_picture_sets_the_measured_south_deflections_against_both_models():
    """Each fall with a published south deflection is drawn reduced by sin λ cos λ, so the
    spherical Earth (4 ω²h²/g) and the uniform model (3/2 ω²h²/g) are one curve each."""
    import math

    from rotframe.commands.history import history_figure
    from rotframe.experiments import experiments, preferred
    from rotframe.parsing import parse_latitude

    (_east, south) = history_figure("reich").panels
    unit = {"(m)": 1.0, "(cm)": 1e-2, "(mm)": 1e-3, "(µm)": 1e-6}[south.ylabel[south.ylabel.rindex("("):]]
    sphere = next(s for s in south.series if s.label.startswith("4 ω²h²/g"))
    uniform = next(s for s in south.series if s.label.startswith("(3/2) ω²h²/g"))
    h = sphere.x[-1]
    assert sphere.y[-1] * unit == pytest.approx(4 * 7.292115e-5 ** 2 * h ** 2 / 9.80665, rel=1e-12)
    assert uniform.y[-1] / sphere.y[-1] == pytest.approx(3 / 8, rel=1e-12)
    falls = [r for r in experiments() if r["kind"] == "fall" and preferred(r, "measured", "south") is not None]
    assert falls
    for record in falls:
        (point,) = [s for s in south.series if s.label.startswith(record["name"])]
        lat = math.radians(parse_latitude(record["latitude"]))
        entry = preferred(record, "measured", "south")
        measured = entry["value_si"] if entry.get("sign_stated", True) else abs(entry["value_si"])
        assert point.y[0] * unit == pytest.approx(measured / (math.sin(lat) * math.cos(lat)), rel=1e-12)
        assert ("N or S" in point.label) == (not entry.get("sign_stated", True))


def test_names_complete_on_tab():
    import os
    import subprocess
    import sys

    rotframe = os.path.join(os.path.dirname(sys.executable), "rotframe")
    done = subprocess.run([rotframe], env={**os.environ, "_ROTFRAME_COMPLETE": "complete_bash",
                                           "COMP_WORDS": "rotframe history re", "COMP_CWORD": "2"},
                          capture_output=True, text=True, timeout=900)
    assert done.stdout.split() == ["reich"]


def test_an_unknown_name_suggests_the_nearest():
    result = runner.invoke(app, ["history", "riech"])
    assert result.exit_code == 2 and "did you mean 'reich'" in result.stderr


# ── issue 23: what the sources leave open ──────────────────────────────────────────────────


def table(*args):
    result = runner.invoke(app, list(args), env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.stderr
    return result.stdout


def test_unconfirmed_figures_are_marked_and_the_record_is_not_verified():
    """hall: the data file lists height, year and latitude as unconfirmed (its source says
    'about twenty meters'); it printed 'a fall of 23 m' and verified: true."""
    [hall] = records("history", "hall")
    flagged = next(r for r in experiments() if r["id"] == "hall")["unverified"]
    assert hall["unconfirmed"] == flagged == ["height", "year", "latitude"]
    assert hall["verified"] is False
    text = table("history", "hall")
    assert "a fall of 23 m (unconfirmed)" in text and "° N (unconfirmed)" in text
    assert "the ratios rest on it" in text
    [listed] = [r for r in records("history") if r["id"] == "hall"]
    assert listed["unconfirmed"] == flagged and "unconfirmed: height, year, latitude" in listed["measured"]


@pytest.mark.parametrize("name", IDS)
def test_verified_is_false_exactly_where_a_figure_is_unconfirmed(name):
    [record] = records("history", name)
    source = next(r for r in experiments() if r["id"] == name)
    assert record["unconfirmed"] == source.get("unverified", [])
    assert record["verified"] == (source["verified"] and not source.get("unverified"))


def test_an_unstated_direction_has_no_sign_and_is_compared_by_size():
    """schlebusch: 'weder nach Norden, noch nach Süden' (sign_stated = false) was shown as
    '158 µm south'."""
    [record] = records("history", "schlebusch")
    [fall] = records("fall", "--height", "85.11 m", "--lat", "51°25'N")
    assert record["measured_south_sign_stated"] is False
    assert record["south_ratio"] == abs(record["measured_south_m"]) / abs(fall["south_sphere_m"])
    assert record["south_residual_m"] == abs(record["measured_south_m"]) - abs(fall["south_sphere_m"])
    text = table("history", "schlebusch")
    assert "158 µm (N or S)" in text and "158 µm south" not in text and "µm north" not in text
    assert "compared with the models by magnitude" in text
    assert "Every measured southward deflection" not in text  # the source says there was none
    [reich] = records("history", "reich")
    assert reich["measured_south_sign_stated"] is True and "4.40 mm south" in table("history", "reich")


@pytest.mark.parametrize("name", IDS)
def test_every_record_has_its_source_line(name):
    """valdivia has only a swing period: its source line was missing."""
    [record] = records("history", name)
    source = next(r for r in experiments() if r["id"] == name)
    urls = {s["url"] for s in source["source"]}
    assert record["citation"] and record["citation"].rsplit("<", 1)[1].rstrip(">") in urls
    assert "source: " in table("history", name)


def test_the_docs_ratios_are_the_commands():
    """docs/history-sources.md divided by the uniform model's south deflection, the command by
    the spherical Earth's (×55 against ×20.6 for Schlebusch): one definition now."""
    import pathlib
    import re

    text = (pathlib.Path(__file__).parent.parent / "docs" / "history-sources.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| (\w+) \(\d[^|]*\|[^|]*\|[^|]*\|[^|]*\|[^|]*\| ≈ ([\d.]+)", text, flags=re.M)
    assert {name for name, _ in rows} == {r["id"] for r in experiments() if r["kind"] == "fall"}
    for name, shown in rows:
        [record] = records("history", name)
        assert float(shown) == pytest.approx(record["south_ratio"], rel=0.03), name
