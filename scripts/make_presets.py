#!/usr/bin/env python3
"""Writes the built-in real-scale scenarios (scenarios/*.json) from the published figures that
README "Real cranes: the presets" cites. The profiles are built, not measured: ship rows at
2.5 m pitch with ISO boxes of 2.591 m stacked on hatch covers, the hull side, the quay and the
truck lanes under the portal. x is measured from the waterside crane rail, positive seaward, so
a discharge runs toward -x and a load toward +x. Run it again after changing a number here."""
import json
import pathlib

TIER = 2.591           # m, ISO 668 box height
ROW_PITCH = 2.5        # m, Liftech row pitch
BOX_WIDTH = 2.438      # m, ISO 668
CHASSIS_DECK = 1.5     # m above the quay, a typical terminal chassis (estimate)
HEADROOM = 2.0         # m from the trolley rail down to the spreader's underside at full lift (estimate)
CLEARANCE = 0.5        # m kept above every stack while the box moves
# The vertical lift-off and set-down (issue 9): a box on a chassis beside a loaded lane, or on a
# stack beside a neighbour one tier higher, rises one tier and the clearance straight up before
# it moves sideways (3.2 m: 2.591 + 0.5 and the timed ends' plan margin, rounded up); a box on a
# stack between equal neighbours rises the clearance (0.6 m).
TIER_LIFT = 3.2
CLEARANCE_LIFT = 0.6
# Timed ends at N 30, d 2, 8 time intervals: the default discretization (README "Timed ends").
DISCRETIZATION = {"intervals": 30, "degree": 2, "aux_degree": 1, "grid": "uniform",
                  "phases": "timed_ends", "time_intervals": 8}


def stacks_for(rows, hatch_height, first_row_x, hull_side_x, truck_lanes):
    """The step profile: truck lanes (chassis, or chassis with a box), the hull side and one
    stack per ship row, sorted and non-overlapping (rows leave the 62 mm gaps between boxes)."""
    stacks = []
    for x, loaded in truck_lanes:
        height = CHASSIS_DECK + (TIER if loaded else 0.0)
        stacks.append({"from": x - 1.25, "to": x + 1.25, "height": round(height, 3)})
    stacks.append({"from": hull_side_x, "to": hull_side_x + 1.0, "height": hatch_height + 0.5})
    for i, tiers in enumerate(rows):
        centre = first_row_x + i * ROW_PITCH
        stacks.append({"from": round(centre - BOX_WIDTH / 2, 4), "to": round(centre + BOX_WIDTH / 2, 4),
                       "height": round(hatch_height + tiers * TIER, 4)})
    return sorted(stacks, key=lambda s: s["from"])


def clipped(stacks, a, b):
    """The stacks over the travel [min(a, b), max(a, b)], cut at its ends."""
    lo, hi = min(a, b), max(a, b)
    return [dict(s, **{"from": max(s["from"], lo), "to": min(s["to"], hi)})
            for s in stacks if s["to"] > lo and s["from"] < hi]


def row_x(first_row_x, row):
    return first_row_x + row * ROW_PITCH


TROLLEY_ACCELERATION = 0.78  # m/s^2, derived from the BCT Gdynia tender's ramp times
HOIST_ACCELERATION = 0.67    # m/s^2 up, laden, the same source
TROLLEY_SPEED = 4.0          # m/s, 240 m/min: ZPMC for DP World Australia (2018)
HOIST_SPEED_LADEN = 1.5      # m/s, 90 m/min laden: the same crane


def move(name, trolley, payload, rail, start, end, stacks, lift, lower, drive_limits_and_box=True):
    """A scenario: start and end are (x, depth) of the box's bottom face, lift and lower the
    vertical rise and descent there (m); the force limits give
    the published accelerations to trolley and payload together (trolley) and to the payload
    (hoist), the speed limits are the post-Panamax crane's (laden hoist), and the box is an ISO
    one, so its whole bottom clears the stacks. Without drive_limits_and_box: no speed limits
    and a point payload (see megamax_load)."""
    scenario = {
        "name": name,
        "crane": {"trolley_mass": trolley, "payload_mass": payload, "gravity": 9.81},
        "regeneration": {"trolley": 0.8, "hoist": 0.8},
        "rail_height": rail,
        "start": {"x": start[0], "depth": start[1], "lift": lift},
        "end": {"x": end[0], "depth": end[1], "lower": lower},
        "stacks": clipped(stacks, start[0], end[0]),
        "limits": {"min_depth": HEADROOM + TIER, "rope_length": [1.0, rail], "sway_angle": 0.1,
                   "trolley_force": [-round((trolley + payload) * TROLLEY_ACCELERATION, -3),
                                     round((trolley + payload) * TROLLEY_ACCELERATION, -3)],
                   "hoist_force": [0.0, round(payload * (9.81 + HOIST_ACCELERATION))],
                   "clearance": CLEARANCE,
                   "trolley_speed": TROLLEY_SPEED, "hoist_speed": HOIST_SPEED_LADEN},
        "container": {"width": BOX_WIDTH, "height": TIER},
        "discretization": dict(DISCRETIZATION),
        "objective": {"time_scale": 60.0, "energy_scale": 3.6e6},
        "alpha": 0.5,
    }
    if not drive_limits_and_box:
        del scenario["limits"]["trolley_speed"], scenario["limits"]["hoist_speed"]
        del scenario["container"]
    return scenario


def post_panamax_discharge():
    # 18 rows across (Liftech: 47.4-51.4 m outreach); hatch covers 14 m above the quay (estimate).
    first_row, hatch = 8.0, 14.0
    rows = [5, 6, 6, 7, 7, 7, 7, 7, 7, 7, 6, 6, 6, 5, 5, 4, 4, 3]
    pick_row = 8                     # the box on top of its 8th tier, neighbours at 7 tiers
    rail = 38.0 + HEADROOM           # 38 m lift under spreader
    lanes = [(-10.0, False), (-14.0, True), (-6.0, True)]
    start_x = row_x(first_row, pick_row)
    box_bottom = round(hatch + rows[pick_row] * TIER, 4)  # on the 7 tiers left behind, as stored
    return move("post-panamax-discharge", 35000.0, 65000.0, rail,
                (start_x, rail - box_bottom), (-10.0, rail - CHASSIS_DECK),
                stacks_for(rows, hatch, first_row, 5.0, lanes),
                lift=CLEARANCE_LIFT, lower=TIER_LIFT)  # between equal neighbours; beside a loaded lane


def megamax_load():
    # 25 rows (73 m outreach), hatch covers 16 m above the quay (estimate), 51 m lift.
    first_row, hatch = 10.0, 16.0
    rows = [6, 7, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 8, 8, 8, 7, 7, 6, 5, 4, 3]
    place_row = 20                   # onto 7 tiers, its neighbours at 7 and 6
    rail = 51.0 + HEADROOM
    lanes = [(-10.0, False), (-14.0, True), (-6.0, True)]
    end_x = row_x(first_row, place_row)
    # No speed limits and a point payload, for now: with them the 38 m lift out of the truck
    # lane, nearly vertical in x_p, takes 300-600 cold iterations and is not always verified
    # (measured at hoist limits of 1.5, 2.0 and 2.6 m/s); the timed lift-off of issue 9 is the
    # remedy. No mega-max hoist speed is published either.
    return move("megamax-load", 40000.0, 37000.0, rail,
                (-10.0, rail - CHASSIS_DECK), (end_x, rail - round(hatch + rows[place_row] * TIER, 4)),
                stacks_for(rows, hatch, first_row, 7.0, lanes),
                # off the chassis beside a loaded lane; onto 7 tiers, a row away from 8
                lift=TIER_LIFT, lower=TIER_LIFT, drive_limits_and_box=False)


if __name__ == "__main__":
    folder = pathlib.Path(__file__).resolve().parent.parent / "scenarios"
    for scenario in (post_panamax_discharge(), megamax_load()):
        path = folder / (scenario["name"].replace("-", "_") + ".json")
        path.write_text(json.dumps(scenario, indent=1) + "\n")
        print("wrote", path)
