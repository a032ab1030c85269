"""``python -m auvlib size ...``: every hardware calculator from the shell.

Subcommands: ``hull``, ``pressure-hull``, ``water``, ``trim``, ``drag``, ``power``, ``battery``,
``endurance``, ``sensors``, ``coefficients`` and ``design``. SI units (metres, kilograms, watts,
pascals), angles in degrees where the flag says ``-deg``. Numbers come from flags or from a design
file (``--design FILE``, the schema of :mod:`auvlib.hardware.design`); a flag overrides the file.
``size design FILE`` runs every calculator on one file and ``--report OUT.html`` writes a one-page
report with its figures.

Exit status: 0 with the result (``--json``: one JSON object); 2 with one line naming the flag (or
the design-file field), its unit and its range for a bad argument; 1 with one line when the
inputs are valid but a result cannot be computed (an unreachable trim, a collapse pressure beyond
any ocean depth, no range-optimal speed below the search limit).
"""

from __future__ import annotations

import sys
from pathlib import Path

from ._common import UsageError, real, subcommand
from ._size_base import add_common_flags, emit_result, handler
from ._size_energy import (
    add_battery_flags,
    add_coefficient_flags,
    add_drag_flags,
    add_sensor_flags,
    cmd_battery,
    cmd_coefficients,
    cmd_drag,
    cmd_endurance,
    cmd_power,
    cmd_sensors,
)
from ._size_hull import (
    add_hull_flags,
    add_pressure_hull_flags,
    add_trim_flags,
    add_water_flags,
    cmd_hull,
    cmd_pressure_hull,
    cmd_trim,
    cmd_water,
)

__all__ = ["register", "main_size"]


# ---- design -------------------------------------------------------------------------------------
def _cmd_design(args) -> int:
    from auvlib.hardware import design as D

    try:
        d = D.load_design(args.file)
        res = D.evaluate(d)
    except D.DesignError as exc:
        raise UsageError(f"{args.file}: {exc}") from None
    if args.report is not None:
        from auvlib.viz.hardware import design_report_html

        out = Path(args.report)
        if out.suffix.lower() not in (".html", ".htm"):
            raise UsageError(f"--report must name an .html file, got {args.report!r}")
        try:
            html = design_report_html(d, res)
            out.write_text(html, encoding="utf-8")
        except OSError as exc:
            raise UsageError(f"--report: cannot write {args.report!r} ({exc.strerror})") from None
        res["report"] = str(out)
    return emit_result(res, args)


# ---- registration -------------------------------------------------------------------------------
def register(subparsers) -> None:
    """Add the ``size`` command group and its subcommands.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands.
    """
    size = subparsers.add_parser(
        "size",
        help="hardware sizing calculators",
        description="Hardware sizing calculators (SI units; --json prints one JSON object; "
        "exit 2 for a bad argument, 1 when a result cannot be computed).",
    )
    sub = size.add_subparsers(dest="size_command", metavar="WHAT", parser_class=type(size))
    sub.required = True

    p = subcommand(
        sub, "hull", "Myring hull: length, volume, areas, CB, fineness", handler(cmd_hull)
    )
    add_hull_flags(p)
    add_common_flags(p)

    p = subcommand(
        sub,
        "pressure-hull",
        "pressure hull: collapse pressure and depth, rated depth, governing mode, wall mass",
        handler(cmd_pressure_hull),
    )
    add_pressure_hull_flags(p)
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub,
        "water",
        "seawater density (TEOS-10), viscosity and pressure at a site",
        handler(cmd_water),
    )
    add_water_flags(p)
    add_common_flags(p)

    p = subcommand(
        sub,
        "trim",
        "hydrostatics and the ballast/foam for a pitch and buoyancy target",
        handler(cmd_trim),
    )
    add_hull_flags(p)
    add_trim_flags(p)
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub, "drag", "axial drag, X_uu, tow and electrical power at a speed", handler(cmd_drag)
    )
    add_hull_flags(p)
    add_drag_flags(p)
    p.add_argument(
        "--thrust-kgf",
        dest="thrust_kgf",
        type=real(0.0, 1e5, lo_open=True, unit="kgf"),
        default=None,
        metavar="KGF",
        help="also report the top speed with this thrust [kgf]",
    )
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub,
        "power",
        "hotel load per mission phase and the DC-DC converter check",
        handler(cmd_power),
    )
    p.add_argument(
        "--catalog",
        default=None,
        metavar="CSV",
        help="component catalogue CSV (default: the packaged auvlib/hardware/data/components.csv)",
    )
    p.add_argument(
        "--converter-w",
        type=real(0, 1e6, lo_open=True, unit="W"),
        default=350.0,
        metavar="W",
        help="converter's rated output power [W] (default 350, the JNC350R)",
    )
    p.add_argument(
        "--v-in",
        type=real(0, 1000, lo_open=True, unit="V"),
        default=24.0,
        metavar="V",
        help="converter input voltage [V] (default 24)",
    )
    p.add_argument(
        "--v-out",
        type=real(0, 1000, lo_open=True, unit="V"),
        default=28.0,
        metavar="V",
        help="converter output voltage [V] (default 28)",
    )
    p.add_argument(
        "--i-out-max",
        type=real(0, 1e4, lo_open=True, unit="A"),
        default=12.5,
        metavar="A",
        help="converter output current limit [A] (default 12.5)",
    )
    p.add_argument(
        "--efficiency",
        type=real(0, 1, lo_open=True),
        default=0.9,
        metavar="ETA",
        help="converter efficiency [-], in (0, 1] (default 0.9, our estimate)",
    )
    add_common_flags(p, design=False)

    p = subcommand(
        sub,
        "battery",
        "battery pack mass and volume by chemistry, from usable or nominal energy",
        handler(cmd_battery),
    )
    add_battery_flags(p)
    add_common_flags(p)

    p = subcommand(
        sub,
        "endurance",
        "endurance and range at a speed, and the range-optimal speed",
        handler(cmd_endurance),
    )
    add_hull_flags(p)
    add_battery_flags(p)
    add_drag_flags(p)
    p.add_argument(
        "--hotel-w",
        dest="hotel_w",
        type=real(0, 1e6, lo_open=True, unit="W"),
        default=None,
        metavar="W",
        help="hotel load at the battery (everything but propulsion) [W] > 0",
    )
    p.add_argument(
        "--max-speed",
        dest="max_speed",
        type=real(0.1, 20.0, lo_open=True, unit="m/s"),
        default=5.0,
        metavar="M_S",
        help="upper end of the range-optimal speed search [m/s], in (0.1, 20] (default 5)",
    )
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub,
        "sensors",
        "depth sensor, DVL window, modem budget and USBL range checks",
        handler(cmd_sensors),
    )
    add_sensor_flags(p)
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub,
        "coefficients",
        "the 16 coefficients of the 3-DOF model (3.2)-(3.4) from geometry",
        handler(cmd_coefficients),
    )
    add_hull_flags(p)
    add_coefficient_flags(p)
    add_water_flags(p, depth=False)
    add_common_flags(p)

    p = subcommand(
        sub,
        "design",
        "run every calculator on one design file (and write a report)",
        handler(_cmd_design),
    )
    p.add_argument("file", metavar="FILE", help="design file (YAML or JSON)")
    p.add_argument(
        "--report",
        default=None,
        metavar="OUT.html",
        help="write a one-page, self-contained HTML design report with its figures",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object (SI units)")


def main_size(argv=None) -> int:
    """``python -m auvlib size ...`` on its own (for tests and scripts).

    Parameters
    ----------
    argv : list of str or None
        The arguments after ``size`` (None: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status.
    """
    from . import main

    return main(["size", *(sys.argv[1:] if argv is None else argv)])
