#!/usr/bin/env python3
"""Writes the bad-input corpus: tests/corpus/cases/ and tests/corpus/manifest.tsv.

Every case is one command line of `lookout` on bad input, with the exit code
it must give and a regular expression its output must match (the file, the
line and the key where the input says them). run_corpus.py runs them.

    tests/corpus/make_corpus.py          # rewrite cases/ and manifest.tsv
    tests/corpus/make_corpus.py --check  # exit 1 when the committed files differ

The committed files are what this script writes; edit the script, not them.
Paths in the manifest are relative to the repository root; {out} is a folder
the runner makes up per case and checks is left behind neither created nor
written to.
"""

import re
import struct
import sys
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
CASES = "tests/corpus/cases"

# A valid scenario (tests/scenarios/scenario_file_fixture.cpp's room), by line:
# 1 name, 2 map:, 3 resolution, 4 walls:, 5-8 the boxes, 9 robot:, 10 start,
# 11 goal, 12 humans:, 13 "- name: a", 14 start, 15 route.
ROOM = """name: room
map:
  resolution: 0.05
  walls:
    - box: {center: [2, -0.1], size: [4.4, 0.2]}
    - box: {center: [2, 3.1], size: [4.4, 0.2]}
    - box: {center: [-0.1, 1.5], size: [0.2, 3]}
    - box: {center: [4.1, 1.5], size: [0.2, 3]}
robot:
  start: [0.8, 1.5, 0]
  goal: [3.2, 1.5]
humans:
  - name: a
    start: [2.0, 0.6]
    route: [[2.0, 2.4]]
"""

# A valid ROS map: 4 x 3 free cells of 0.5 m from (0, 0), by line: 1 image,
# 2 resolution, 3 origin, 4 occupied_thresh, 5 free_thresh.
MAP_YAML = "image: {image}\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
FREE_PGM = b"P5\n4 3\n255\n" + bytes([254] * 12)


# What an error line starts with: "FILE:LINE: KEY: ". line 0: the message
# gives no line; None: any line (yaml-cpp's own position for a syntax error).
def where(path, line, key):
    at = r"(:\d+)?" if line is None else (f":{line}" if line else "")
    return re.escape(path) + at + ": " + (re.escape(key) + ": " if key else "") + ".*"


def edited(old, new, text=ROOM):
    assert old in text, old
    return text.replace(old, new, 1)


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(width, height, depth=8, colour=0, idat=None, crc_ok=True):
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, 0)
    head = b"\x89PNG\r\n\x1a\n"
    chunk = png_chunk(b"IHDR", ihdr)
    if not crc_ok:
        chunk = chunk[:-4] + b"\0\0\0\0"
    rows = idat if idat is not None else zlib.compress(b"".join(b"\0" + b"\xfe" * width for _ in range(height)))
    return head + chunk + png_chunk(b"IDAT", rows) + png_chunk(b"IEND", b"")


class Corpus:
    def __init__(self):
        self.files = {}  # name -> bytes
        self.rows = []  # (name, exit, pattern, args)

    def file(self, name, data):
        assert name not in self.files, name
        self.files[name] = data if isinstance(data, bytes) else data.encode()
        return f"{CASES}/{name}"

    def case(self, name, code, pattern, args):
        assert all(r[0] != name for r in self.rows), name
        assert "\t" not in pattern and "\t" not in args
        re.compile(pattern)
        self.rows.append((name, code, pattern, args))

    # A scenario file run through `validate`: exit 2, the file, line and key.
    def scenario(self, name, text, line, key, rule):
        path = self.file(name + ".yaml", text)
        self.case(name, 2, "error: " + where(path, line, key) + rule, f"validate {path}")

    # A map file run through `detect`: exit 2, the file, line and key.
    def map(self, name, yaml_text, line, key, rule, image=None, image_name=None):
        if image is not None:
            self.file(image_name, image)
        path = self.file(name + ".yaml", yaml_text)
        self.case(name, 2, "error: " + where(path, line, key) + rule, f"detect {path} --pose 1,0.75,0")

    # An image behind a valid map YAML: the error is at the YAML's image line.
    def image(self, name, data, rule, ext="pgm"):
        image_name = f"{name}.{ext}"
        self.map(name, MAP_YAML.format(image=image_name), 1, "image", re.escape(f"'{CASES}/{image_name}': ") + rule,
                 image=data, image_name=image_name)

    def write(self):
        folder = HERE / "cases"
        folder.mkdir(exist_ok=True)
        for old in folder.iterdir():
            if old.name not in self.files:
                old.unlink()
        for name, data in self.files.items():
            (folder / name).write_bytes(data)
        (HERE / "manifest.tsv").write_text(self.manifest())

    def manifest(self):
        lines = ["# name\texit\tpattern (Python regex, searched in stdout + stderr)\targuments of lookout "
                 "(written by make_corpus.py: edit it, not this file)"]
        lines += [f"{n}\t{c}\t{p}\t{a}" for n, c, p, a in self.rows]
        return "\n".join(lines) + "\n"

    def check(self):
        folder = HERE / "cases"
        stale = [n for n, d in self.files.items() if not (folder / n).is_file() or (folder / n).read_bytes() != d]
        extra = [p.name for p in folder.iterdir() if p.name not in self.files] if folder.is_dir() else []
        manifest = HERE / "manifest.tsv"
        if not manifest.is_file() or manifest.read_text() != self.manifest():
            stale.append("manifest.tsv")
        if stale or extra:
            print("tests/corpus differs from make_corpus.py: " + ", ".join(stale + extra))
            print("regenerate it: tests/corpus/make_corpus.py")
            return 1
        print(f"tests/corpus matches make_corpus.py ({len(self.rows)} cases)")
        return 0


def scenario_structure(c):
    s = c.scenario
    s("s_empty", "", 0, "", "a scenario file is a mapping")
    s("s_comment_only", "# nothing here\n", 0, "", "a scenario file is a mapping")
    s("s_list", "- map\n- robot\n", 1, "", "a scenario file is a mapping")
    s("s_scalar", "hello\n", 1, "", "a scenario file is a mapping")
    s("s_unclosed_list", edited("goal: [3.2, 1.5]", "goal: [3.2, 1.5"), 12, "", "not valid YAML: end of sequence flow not found")
    s("s_tab_indent", edited("  start: [0.8, 1.5, 0]", "\tstart: [0.8, 1.5, 0]"), 10, "", "not valid YAML: illegal map value")
    s("s_bad_indent", edited("  goal: [3.2, 1.5]", "     goal: [3.2, 1.5]"), 11, "", "not valid YAML: end of map not found")
    s("s_undefined_alias", ROOM + "description: *nothing\n", 16, "", "not valid YAML: the referenced anchor is not defined")
    s("s_garbage", bytes(range(256)) * 4, None, "", "")
    s("s_nul_bytes", ROOM.encode() + b"\0\0\0name: x\n", 16, "", "not valid YAML")
    s("s_truncated", ROOM[: ROOM.index("goal") + 8], 11, "", "not valid YAML: end of sequence flow not found")
    s("s_deep_list", ROOM + "deep: " + "[" * 3000 + "]" * 3000 + "\n", 16, "", "not valid YAML: lists and mappings nested more than 2000 levels deep")
    s("s_deep_map", ROOM + "deep: " + "{a: " * 2500 + "1" + "}" * 2500 + "\n", 16, "", "not valid YAML: lists and mappings nested more than 2000 levels deep")
    s("s_key_list_top", "? [a, b]\n: 1\n" + ROOM, 1, "(top level)", "a key must be a plain name")
    s("s_key_map_top", "? {a: 1}\n: 1\n" + ROOM, 1, "(top level)", "a key must be a plain name")
    s("s_key_list_in_map", edited("map:\n", "map:\n  ? [x]\n  : 2\n"), 3, "map", "a key must be a plain name")
    s("s_key_list_in_robot", edited("robot:\n", "robot:\n  [a]: 1\n"), 10, "robot", "a key must be a plain name")
    s("s_key_list_in_human", edited("    start: [2.0, 0.6]\n", "    start: [2.0, 0.6]\n    [z]: 1\n"), 15, "humans[0]", "a key must be a plain name")
    s("s_key_list_wall_kind", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - {[box]: 1}"), 5, "map.walls[0]", "a key must be a plain name")
    s("s_key_list_trigger", edited("    route: [[2.0, 2.4]]\n", "    route: [[2.0, 2.4]]\n    trigger: {[at_time]: 1}\n"), 16, "humans[0].trigger", "a trigger is one of")
    s("s_dup_top", ROOM + "name: again\n", 16, "name", "key given twice")
    s("s_dup_block", ROOM + "robot:\n  start: [1, 1]\n", 16, "robot", "key given twice")
    s("s_dup_robot_key", edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  goal: [3, 1.5]\n"), 12, "robot.goal", "key given twice")
    s("s_dup_human_key", edited("    start: [2.0, 0.6]\n", "    start: [2.0, 0.6]\n    start: [2.5, 0.6]\n"), 15, "humans[0].start", "key given twice")
    s("s_dup_map_key", edited("  resolution: 0.05\n", "  resolution: 0.05\n  resolution: 0.1\n"), 4, "map.resolution", "key given twice")
    s("s_dup_wall_key", edited("{center: [2, -0.1], size: [4.4, 0.2]}", "{center: [2, -0.1], size: [4.4, 0.2], size: [1, 1]}"), 5, "map.walls[0].box.size", "key given twice")
    s("s_dup_nested", ROOM + "planner:\n  teb:\n    band: {lookahead: 2, lookahead: 3}\n", 18, "planner.teb.band.lookahead", "key given twice")
    s("s_dup_simulation", ROOM + "simulation:\n  seed: 1\n  seed: 2\n", 18, "simulation.seed", "key given twice")
    s("s_unknown_top", ROOM + "robto: {}\n", 16, "robto", "unknown key")
    s("s_unknown_robot", edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  max_speed: 3\n"), 12, "robot.max_speed", "unknown key")
    s("s_unknown_human", edited("    start: [2.0, 0.6]\n", "    start: [2.0, 0.6]\n    sped: 1\n"), 15, "humans[0].sped", "unknown key")
    s("s_unknown_nested", ROOM + "planner:\n  teb:\n    band: {lookahed: 2}\n", 18, "planner.teb.band.lookahed", "unknown key")
    s("s_unknown_wall_key", edited("size: [4.4, 0.2]}", "size: [4.4, 0.2], yaw_deg: 3}"), 5, "map.walls[0].box.yaw_deg", "unknown key")
    s("s_no_map", ROOM[ROOM.index("robot:"):], 1, "map", "is required")
    s("s_no_robot", ROOM[: ROOM.index("robot:")], 1, "robot", "is required")
    s("s_no_start", edited("  start: [0.8, 1.5, 0]\n", ""), 10, "robot.start", "is required")
    s("s_no_human_start", edited("    start: [2.0, 0.6]\n", ""), 13, "humans[0].start", "is required")
    s("s_map_scalar", edited("map:\n  resolution: 0.05\n", "map: 3\nmapx:\n  resolution: 0.05\n"), 2, "map", "expected a mapping")
    s("s_robot_list", ROOM[: ROOM.index("robot:")] + "robot: [1, 2]\n", 9, "robot", "expected a mapping")
    s("s_humans_map", ROOM[: ROOM.index("humans:")] + "humans: {a: 1}\n", 12, "humans", "expected a list of humans")
    s("s_human_scalar", ROOM[: ROOM.index("humans:")] + "humans: [3]\n", 12, "humans[0]", "expected a mapping")
    s("s_no_walls_no_file", edited("  walls:", "  wallz:"), 4, "map.wallz", "unknown key")
    s("s_walls_not_list", ROOM[: ROOM.index("  walls:")] + "  walls: {box: 1}\n" + ROOM[ROOM.index("robot:"):], 4, "map.walls", "expected a list of walls")


def scenario_values(c):
    s = c.scenario
    s("v_start_text", edited("start: [0.8, 1.5, 0]", "start: [0.8, north, 0]"), 10, "robot.start", "expected a number, got 'north'")
    s("v_start_short", edited("start: [0.8, 1.5, 0]", "start: [0.8]"), 10, "robot.start", r"expected \[x, y\] or \[x, y, yaw\]")
    s("v_start_long", edited("start: [0.8, 1.5, 0]", "start: [0.8, 1.5, 0, 1]"), 10, "robot.start", r"expected \[x, y\]")
    s("v_start_scalar", edited("start: [0.8, 1.5, 0]", "start: 0.8"), 10, "robot.start", r"expected \[x, y\]")
    s("v_start_nan", edited("start: [0.8, 1.5, 0]", "start: [.nan, 1.5, 0]"), 10, "robot.start", "must be a finite number")
    s("v_start_inf", edited("start: [0.8, 1.5, 0]", "start: [.inf, 1.5, 0]"), 10, "robot.start", "must be a finite number")
    s("v_start_overflow", edited("start: [0.8, 1.5, 0]", "start: [1e400, 1.5, 0]"), 10, "robot.start", "")
    s("v_start_far", edited("start: [0.8, 1.5, 0]", "start: [1e300, 1.5, 0]"), 10, "robot.start", "lies outside the map")
    s("v_human_start_3", edited("start: [2.0, 0.6]", "start: [2.0, 0.6, 1]"), 14, "humans[0].start", r"expected a point \[x, y\]")
    s("v_route_map", edited("route: [[2.0, 2.4]]", "route: {a: 1}"), 15, "humans[0].route", "expected a list of waypoints")
    s("v_route_point_text", edited("route: [[2.0, 2.4]]", "route: [[2.0, x]]"), 15, r"humans[0].route[0]", "expected a number")
    s("v_route_wait_negative", edited("route: [[2.0, 2.4]]", "route: [{at: [2.0, 2.4], wait: -1}]"), 15, "humans[0].route[0].wait", "must not be negative")
    s("v_route_no_at", edited("route: [[2.0, 2.4]]", "route: [{wait: 1}]"), 15, "humans[0].route[0].at", "is required")
    s("v_loop_one_point", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    loop: true"), 16, "humans[0].loop", "a looping route needs at least 2 waypoints")
    s("v_loop_not_bool", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    loop: maybe"), 16, "humans[0].loop", "expected true or false")
    s("v_two_names", ROOM + "  - name: a\n    start: [3.0, 2.4]\n", 16, "humans[1].name", "two humans are named 'a'")
    s("v_seed_negative", ROOM + "simulation: {seed: -1}\n", 16, "simulation.seed", "expected a non-negative whole number")
    s("v_seed_float", ROOM + "simulation: {seed: 1.5}\n", 16, "simulation.seed", "expected a non-negative whole number")
    s("v_seed_huge", ROOM + "simulation: {seed: 99999999999999999999999}\n", 16, "simulation.seed", "expected a non-negative whole number")
    s("v_rays_float", ROOM.replace("robot:\n", "robot:\n  sensors: {lidar: {rays: 1.5}}\n"), 10, "robot.sensors.lidar.rays", "expected a whole number")
    s("v_rays_huge", ROOM.replace("robot:\n", "robot:\n  sensors: {lidar: {rays: 10000000000}}\n"), 10, "robot.sensors.lidar.rays", "got 10000000000")
    s("v_profile_unknown", ROOM + "planner: {profile: fast}\n", 16, "planner.profile", "")
    s("v_collision_unknown", ROOM + "simulation: {end_on_collision: sometimes}\n", 16, "simulation.end_on_collision", "")
    s("v_camera_unknown", ROOM + "render: {camera: drone}\n", 16, "render.camera", "")
    s("v_algorithm_unknown", ROOM + "planner:\n  teb:\n    optimizer: {algorithm: newton}\n", 18, "planner.teb.optimizer.algorithm", "")
    s("v_trigger_unknown", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    trigger: whenever"), 16, "humans[0].trigger", "unknown trigger 'whenever'")
    s("v_trigger_needs_value", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    trigger: at_time"), 16, "humans[0].trigger", "needs a value")
    s("v_trigger_two_kinds", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    trigger: {at_time: 1, robot_within: 2}"), 16, "humans[0].trigger", "a trigger is one of")
    s("v_trigger_time_huge", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    trigger: {at_time: 1e300}"), 16, "humans[0].trigger.at_time", "got 1e")
    s("v_trigger_line_point", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4]]\n    trigger: {robot_crosses: [[1, 1], [1, 1]]}"), 16, "humans[0].trigger.robot_crosses", "two different end points")
    s("v_wall_unknown_kind", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - circle: {center: [2, 0]}"), 5, "map.walls[0].circle", "unknown wall kind")
    s("v_wall_two_kinds", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - {box: {center: [2, 0], size: [1, 1]}, segment: {}}"), 5, "map.walls[0]", "a wall is one of")
    s("v_polygon_two_points", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - polygon: [[0, 0], [1, 1]]"), 5, "map.walls[0].polygon", "at least 3 points")
    s("v_polygon_flat", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - polygon: [[0, 0], [1, 1], [2, 2]]"), 5, "map.walls[0].polygon", "must enclose an area")
    s("v_segment_zero", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - segment: {from: [1, 1], to: [1, 1]}"), 5, "map.walls[0].segment.to", "two different end points")
    s("v_segment_no_to", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - segment: {from: [1, 1]}"), 5, "map.walls[0].segment.to", "is required")
    s("v_box_zero", edited("size: [4.4, 0.2]", "size: [0, 0.2]"), 5, "map.walls[0].box.size", "must be greater than 0")
    s("v_box_yaw_huge", edited("size: [4.4, 0.2]}", "size: [4.4, 0.2], yaw: 100}"), 5, "map.walls[0].box.yaw", "must be between -10 and 10")
    s("v_wall_tiny", edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - box: {center: [2, 1], size: [0.001, 0.001]}"), 5, "map.walls[0].box", "smaller than 1 cm")
    s("v_map_file_missing", edited("  resolution: 0.05\n", "  file: nowhere.yaml\n"), 3, "map.file", "no such map file")
    s("v_resolution_too_fine", edited("resolution: 0.05", "resolution: 0.0001"), 3, "map.resolution", "cells")
    s("v_resolution_tiny", edited("resolution: 0.05", "resolution: 1e-300"), 3, "map.resolution", r"must be between 0.0001 and 10, got 1e-300")
    s("v_resolution_text", edited("resolution: 0.05", "resolution: fine"), 3, "map.resolution", "expected a number, got 'fine'")


def scenario_placement(c):
    s = c.scenario
    s("p_start_in_wall", edited("start: [0.8, 1.5, 0]", "start: [0.1, 1.5, 0]"), 10, "robot.start", "inside a wall")
    s("p_start_outside", edited("start: [0.8, 1.5, 0]", "start: [50, 1.5, 0]"), 10, "robot.start", "lies outside the map")
    s("p_goal_in_wall", edited("goal: [3.2, 1.5]", "goal: [4.1, 1.5]"), 11, "robot.goal", "inside a wall")
    s("p_human_in_wall", edited("start: [2.0, 0.6]", "start: [2.0, 0.1]"), 14, "humans[0].start", "inside a wall")
    s("p_waypoint_in_wall", edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.9]]"), 15, r"humans[0].route[0]", "inside a wall")
    s("p_humans_overlap", ROOM + "  - name: b\n    start: [2.3, 0.6]\n", 17, "humans[1].start", "starts overlapping human 'a'")
    s("p_human_on_robot", ROOM + "  - name: b\n    start: [0.8, 1.5]\n", 17, "humans[1].start", "starts overlapping the robot")
    crowd = ROOM[: ROOM.index("  - name: a")] + "".join("  - start: [2, 1]\n" for _ in range(250))
    s("p_crowd_at_a_point", crowd, 213, "humans[200]", "at most 200 humans")
    s("p_same_point_two", ROOM + "  - name: b\n    start: [2.0, 0.6]\n", 17, "humans[1].start", "overlapping")


# Keys of the field lists with a physical meaning, each refused above its
# upper bound (1e300 m/s, 1e300 m, ...) through --set on the valid room.
SET_KEYS = [
    "robot.goal_tolerance", "robot.radius", "robot.limits.max_forward", "robot.limits.max_backward",
    "robot.limits.max_turn", "robot.limits.max_linear_accel", "robot.limits.max_angular_accel",
    "robot.sensors.lidar.range_max", "robot.sensors.map_scan.range_max", "robot.sensors.lidar.range_noise_stddev",
    "perception.tracker.forget_time", "perception.tracker.prediction_horizon",
    "perception.tracker.prediction_dt", "perception.invisible_humans.detection_radius",
    "perception.invisible_humans.alpha", "perception.passages.max_base", "planner.global.snap_radius",
    "planner.simple.lookahead", "planner.simple.plan_horizon", "planner.simple.goal_tolerance",
    "planner.teb.band.lookahead", "planner.teb.band.goal_tolerance", "planner.teb.band.dt_max",
    "planner.teb.modes.pass_through_speed", "planner.teb.modes.hold_time", "planner.teb.optimizer.max_time_ms",
    "planner.teb.invisible_human.human_speed", "planner.teb.invisible_human.weight",
    "planner.teb.time_to_collision.threshold", "planner.teb.visibility.range", "simulation.time_limit",
    "simulation.time_step", "simulation.control_rate", "render.follow_extent", "render.fps",
    "variation.robot.start_radius", "map.margin",
]


def set_overrides(c):
    room = c.file("room.yaml", ROOM)
    for key in SET_KEYS:
        name = "set_" + key.replace(".", "_") + "_huge"
        c.case(name, 2, "error: --set: " + re.escape(key) + ": must be .*got 1e\\+300", f"run {room} --set {key}=1e300 --out {{out}}")
    for key in SET_KEYS[:12]:
        name = "set_" + key.replace(".", "_") + "_negative"
        c.case(name, 2, "error: --set: " + re.escape(key) + ": must be .*got -1", f"run {room} --set {key}=-1 --out {{out}}")
    for value, rule in [(".nan", "must be a finite number"), (".inf", "must be a finite number"),
                        ("fast", "expected a number, got 'fast'"), ("[1, 2]", "expected a number")]:
        name = "set_max_forward_" + re.sub(r"\W", "", value)
        c.case(name, 2, "error: --set: robot.limits.max_forward: " + re.escape(rule),
               f"run {room} --set 'robot.limits.max_forward={value}' --out {{out}}")
    c.case("set_prediction_steps", 2, re.escape("perception.tracker.prediction_horizon: must be at most 1000 prediction_dt steps"),
           f"run {room} --set perception.tracker.prediction_horizon=60 --set perception.tracker.prediction_dt=0.001 --out {{out}}")
    c.case("set_physics_steps", 2, re.escape("simulation.time_limit: must be at most 10000000 physics steps"),
           f"run {room} --set simulation.time_step=0.0001 --set simulation.time_limit=86400 --out {{out}}")
    c.case("set_unknown_key", 2, "error: --set: planner.teb.band.lookahed: unknown key",
           f"run {room} --set planner.teb.band.lookahed=2 --out {{out}}")
    c.case("set_no_equals", 2, "error: --set: robot.limits.max_forward: expected KEY=VALUE",
           f"run {room} --set robot.limits.max_forward --out {{out}}")
    c.case("set_empty_part", 2, "error: --set: planner..weight: a key is dotted names",
           f"run {room} --set planner..weight=1 --out {{out}}")
    c.case("set_into_scalar", 2, "error: --set: name.x: 'name' is not a mapping",
           f"run {room} --set name.x=1 --out {{out}}")
    c.case("set_bad_yaml", 2, "error: --set: robot.radius: the value '\\[1' is not valid YAML",
           f"run {room} --set 'robot.radius=[1' --out {{out}}")
    c.case("set_list_key", 2, "error: --set: robot: a key must be a plain name",
           f"run {room} --set 'robot={{[a]: 1}}' --out {{out}}")


def map_yaml(c):
    m = c.map
    c.file("free.pgm", FREE_PGM)
    good = MAP_YAML.format(image="free.pgm")
    m("m_missing_image_key", good.replace("image: free.pgm\n", ""), 1, "image", "missing required key")
    m("m_image_not_found", MAP_YAML.format(image="nothere.pgm"), 1, "image", "image file '.*nothere.pgm' not found")
    m("m_image_empty", good.replace("image: free.pgm", "image: ''"), 1, "image", "must be a non-empty string")
    m("m_image_list", good.replace("image: free.pgm", "image: [a]"), 1, "image", "must be a non-empty string")
    m("m_resolution_zero", good.replace("resolution: 0.5", "resolution: 0"), 2, "resolution", "must be > 0")
    m("m_resolution_negative", good.replace("resolution: 0.5", "resolution: -1"), 2, "resolution", "must be > 0")
    m("m_resolution_tiny", good.replace("resolution: 0.5", "resolution: 1e-300"), 2, "resolution", "must be between 0.0001 and 10")
    m("m_resolution_huge", good.replace("resolution: 0.5", "resolution: 1e300"), 2, "resolution", "must be between 0.0001 and 10")
    m("m_resolution_text", good.replace("resolution: 0.5", "resolution: fine"), 2, "resolution", "must be a number, got 'fine'")
    m("m_resolution_nan", good.replace("resolution: 0.5", "resolution: .nan"), 2, "resolution", "must be a finite number")
    m("m_origin_short", good.replace("origin: [0.0, 0.0, 0.0]", "origin: [0, 0]"), 3, "origin", r"must be a list \[x, y, yaw\]")
    m("m_origin_scalar", good.replace("origin: [0.0, 0.0, 0.0]", "origin: 0"), 3, "origin", "must be a list")
    m("m_origin_yaw", good.replace("origin: [0.0, 0.0, 0.0]", "origin: [0, 0, 0.5]"), 3, "origin", "not supported")
    m("m_origin_huge", good.replace("origin: [0.0, 0.0, 0.0]", "origin: [1e300, 0, 0]"), 3, "origin", "within 100 km")
    m("m_origin_inf", good.replace("origin: [0.0, 0.0, 0.0]", "origin: [.inf, 0, 0]"), 3, "origin", "must be a finite number")
    m("m_negate_maybe", good + "negate: maybe\n", 6, "negate", "must be 0, 1, true or false")
    m("m_occupied_high", good.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"), 4, "occupied_thresh", r"must be in \[0, 1\]")
    m("m_free_negative", good.replace("free_thresh: 0.196", "free_thresh: -0.1"), 5, "free_thresh", r"must be in \[0, 1\]")
    m("m_thresholds_order", good.replace("free_thresh: 0.196", "free_thresh: 0.7"), 5, "free_thresh", "must be below occupied_thresh")
    m("m_thresholds_equal", good.replace("free_thresh: 0.196", "free_thresh: 0.65"), 5, "free_thresh", "must be below occupied_thresh")
    m("m_mode_raw", good + "mode: raw\n", 6, "mode", "mode 'raw' is not supported")
    m("m_mode_unknown", good + "mode: fancy\n", 6, "mode", "must be trinary or scale")
    m("m_unknown_key", good + "occupied_tresh: 0.6\n", 6, "occupied_tresh", "unknown key")
    m("m_dup_key", good + "resolution: 0.1\n", 6, "resolution", "key given twice")
    m("m_list_key", good + "? [a]\n: 1\n", 6, "?", "unknown key")
    m("m_not_mapping", "- image\n", 1, "", "a map file must be a YAML mapping")
    m("m_empty", "", 0, "", "a map file must be a YAML mapping")
    m("m_syntax", good.replace("origin: [0.0, 0.0, 0.0]", "origin: [0.0, 0.0"), 4, "", "YAML syntax error: end of sequence flow not found")
    m("m_deep", "image: " + "[" * 3000 + "]" * 3000 + "\n", 1, "", "YAML syntax error: lists and mappings nested more than 2000 levels deep")
    m("m_garbage", bytes(range(1, 256)) * 3, None, "", "")
    c.case("m_file_missing", 2, "error: " + re.escape(f"{CASES}/absent.yaml") + ": map file not found",
           f"detect {CASES}/absent.yaml --pose 1,1,0")
    m("m_image_is_folder", MAP_YAML.format(image="."), 1, "image", "not found")
    m("m_image_is_yaml", MAP_YAML.format(image="m_image_is_yaml.yaml"), 1, "image", "not a PGM")
    # Through a scenario: the map file's own error.
    mp = c.file("m_scn_map.yaml", good.replace("resolution: 0.5", "resolution: -2"))
    c.scenario("m_scenario_bad_map", ROOM.replace("  resolution: 0.05\n", "  file: m_scn_map.yaml\n"), 2, "resolution",
               "must be > 0")
    c.rows[-1] = (c.rows[-1][0], 2, "error: " + re.escape(mp) + ":2: resolution: must be > 0", c.rows[-1][3].replace("validate", "run") + " --out {out}")


def images(c):
    i = c.image
    i("i_empty", b"", "not a PGM \\(P5 or P2\\) or PNG image")
    i("i_text", b"hello map\n", "not a PGM")
    i("i_p6_colour", b"P6\n4 3\n255\n" + bytes(36), "not a PGM")
    i("i_p5_no_size", b"P5\n", "PGM is malformed or truncated")
    i("i_p5_half_header", b"P5\n4", "PGM is malformed or truncated")
    i("i_p5_no_maxval", b"P5\n4 3\n", "PGM is malformed or truncated")
    i("i_p5_letters", b"P5\nfour three\n255\n", "PGM is malformed or truncated")
    i("i_p5_negative", b"P5\n-4 3\n255\n", "PGM is malformed or truncated")
    i("i_p5_zero_width", b"P5\n0 3\n255\n", "image has no pixels")
    i("i_p5_zero_height", b"P5\n4 0\n255\n", "image has no pixels")
    i("i_p5_2to32", b"P5\n4294967296 4294967296\n255\n", r"image is too large \(4294967296 x 4294967296 pixels")
    i("i_p5_2to31_square", b"P5\n2147483648 2147483648\n255\n", "image is too large")
    i("i_p5_one_long_side", b"P5\n134217728 1\n255\n", "image is too large")
    i("i_p5_too_many_cells", b"P5\n10000 10000\n255\n", "image is too large")
    i("i_p5_number_overflow", b"P5\n99999999999999999999 3\n255\n", "PGM number is too large")
    i("i_p5_maxval_zero", b"P5\n4 3\n0\n" + bytes(12), "PGM maxval must be in 1..65535")
    i("i_p5_maxval_big", b"P5\n4 3\n70000\n" + bytes(24), "PGM maxval must be in 1..65535")
    i("i_p5_truncated", b"P5\n4 3\n255\n\x01\x02", "PGM pixel data is truncated")
    i("i_p5_no_pixels", b"P5\n4 3\n255\n", "PGM pixel data is truncated")
    i("i_p5_16bit_truncated", b"P5\n4 3\n65535\n" + bytes(23), "PGM pixel data is truncated")
    i("i_p2_truncated", b"P2\n4 3\n255\n1 2 3\n", "PGM is malformed or truncated")
    i("i_p2_sample_high", b"P2\n2 1\n100\n50 200\n", "PGM sample exceeds maxval")
    i("i_p2_garbage", b"P2\n2 1\n255\n1 x\n", "PGM is malformed or truncated")
    i("i_p2_comment_only", b"P2\n# 4 3 255\n", "PGM is malformed or truncated")
    i("i_png_signature_only", b"\x89PNG\r\n\x1a\n", "not a readable PNG image")
    i("i_png_bad_crc", png(4, 3, crc_ok=False), r"not a readable PNG image \(libpng: IHDR: CRC error\)", "png")
    i("i_png_no_idat", png(4, 3)[:33] + png_chunk(b"IEND", b""), "not a readable PNG image", "png")
    i("i_png_truncated", png(4, 3)[:45], "not a readable PNG image", "png")
    i("i_png_bad_zlib", png(4, 3, idat=b"not zlib at all"), "not a readable PNG image", "png")
    i("i_png_zero_width", png(0, 3, idat=b""), "not a readable PNG image", "png")
    i("i_png_2to31", png(2**31 - 1, 2**31 - 1, idat=b""), "image is too large|not a readable PNG image", "png")
    i("i_png_too_many_cells", png(10000, 10000, idat=b""), "image is too large", "png")
    i("i_png_bad_depth", png(4, 3, depth=3), "not a readable PNG image", "png")
    i("i_png_bad_colour", png(4, 3, colour=1), "not a readable PNG image", "png")
    i("i_png_garbage", b"\x89PNG\r\n\x1a\n" + bytes(range(256)) * 2, "not a readable PNG image", "png")
    i("i_png_named_pgm", b"P5\n4 3\n255", "PGM header is malformed", "png")


def pose_files(c):
    c.file("poses_map.pgm", FREE_PGM)
    mp = c.file("poses_map.yaml", MAP_YAML.format(image="poses_map.pgm"))
    cases = [
        ("pose_two_numbers", "1,0.75\n", 1, "expects x,y,yaw"),
        ("pose_four_numbers", "1,0.75,0,1\n", 1, "expects x,y,yaw"),
        ("pose_text", "x,y,z\n", 1, "expects x,y,yaw"),
        ("pose_nan", "nan,0.75,0\n", 1, "expects x,y,yaw"),
        ("pose_inf", "inf,0.75,0\n", 1, "expects x,y,yaw"),
        ("pose_huge", "1e400,0.75,0\n", 1, "expects x,y,yaw"),
        ("pose_second_line", "1,0.75,0\n1;0.75;0\n", 2, "expects x,y,yaw"),
        ("pose_after_comment", "# poses\nx,y,yaw\n1,0.75,0\n\n1,0.75,\n", 5, "expects x,y,yaw"),
        ("pose_garbage", "\x01\x02\x03\n", 1, "expects x,y,yaw"),
        ("pose_spaces", "1 0.75 0\n", 1, "expects x,y,yaw"),
    ]
    for name, text, line, rule in cases:
        p = c.file(name + ".csv", text)
        c.case(name, 2, "error: " + re.escape(p) + f":{line}: pose: " + rule, f"detect {mp} --poses {p}")
    for name, text in [("pose_empty", ""), ("pose_header_only", "x,y,yaw\n"), ("pose_comments_only", "# a\n# b\n")]:
        p = c.file(name + ".csv", text)
        c.case(name, 2, "error: " + re.escape(p) + ": holds no pose", f"detect {mp} --poses {p}")
    c.case("pose_file_missing", 2, "error: " + re.escape(f"{CASES}/absent.csv") + ": cannot open the pose file",
           f"detect {mp} --poses {CASES}/absent.csv")
    c.case("pose_off_map", 2, "error: pose is outside the map", f"detect {mp} --pose 100,100,0")
    c.case("pose_flag_short", 2, "error: --pose: expects X,Y,YAW", f"detect {mp} --pose 1,2")
    c.case("pose_flag_text", 2, "error: --pose: expects X,Y,YAW", f"detect {mp} --pose a,b,c")
    c.case("pose_flag_nan", 2, "error: --pose: expects X,Y,YAW", f"detect {mp} --pose nan,1,0")
    c.case("pose_none", 2, "error: --pose: give --pose X,Y,YAW or --poses FILE.csv", f"detect {mp}")
    c.case("pose_both", 2, "excludes", f"detect {mp} --pose 1,1,0 --poses {CASES}/pose_empty.csv")


def command_lines(c):
    room = f"{CASES}/room.yaml"
    c.case("cli_no_command", 2, "A subcommand is required", "")
    c.case("cli_unknown_command", 2, "error: unknown command 'walk' \\(known: run, validate", "walk")
    c.case("cli_unknown_option", 2, "--fast", f"run {room} --fast --out {{out}}")
    c.case("cli_run_no_scenario", 2, "scenario is required", "run --out {out}")
    c.case("cli_run_missing_file", 2, "error: " + re.escape(f"{CASES}/absent.yaml") + ": no such scenario file",
           f"run {CASES}/absent.yaml --out {{out}}")
    c.case("cli_run_folder_as_file", 2, "no such scenario file", f"run {CASES} --out {{out}}")
    c.case("cli_seed_negative", 2, "--seed: '-1' is not a seed", f"run {room} --seed -1 --out {{out}}")
    c.case("cli_seed_text", 2, "--seed", f"run {room} --seed abc --out {{out}}")
    c.case("cli_seed_huge", 2, "--seed: '99999999999999999999999' is not a seed", f"run {room} --seed 99999999999999999999999 --out {{out}}")
    c.case("cli_planner_unknown", 2, "error: --planner: unknown planner profile 'fast'", f"run {room} --planner fast --out {{out}}")
    # The cases folder holds a summary.json, so it holds an earlier run.
    c.file("summary.json", '{"schema_version": 2, "files": ["log.csv", "summary.json"]}\n')
    c.case("cli_out_holds_run", 2, "error: " + re.escape(CASES) + ": --out: holds an earlier run .*--force",
           f"run {room} --out {CASES}")
    c.case("cli_video_avi", 2, "error: .*: --video: must name an .mp4 .*, .webm .* or .gif file", f"run {room} --video {{out}}/v.avi --out {{out}}")
    c.case("cli_out_in_proc", 2, "--out: cannot create the output folder", f"run {room} --out /proc/lookout/out")
    c.case("cli_out_is_file", 2, "--out: cannot create the output folder", f"run {room} --out {room}")
    c.case("cli_validate_missing", 2, "no such scenario file", f"validate {CASES}/absent.yaml")
    c.case("cli_validate_two", 2, "was not expected", f"validate {room} {room}")
    # Warnings, which --strict makes errors: each names the file, line and key.
    last_wall = "    - box: {center: [4.1, 1.5], size: [0.2, 3]}\n"
    for name, text, line, key, rule in [
        ("w_start_no_yaw", edited("start: [0.8, 1.5, 0]", "start: [0.8, 1.5]"), 10, "robot.start", "no yaw given"),
        ("w_goal_unreachable", edited(last_wall, last_wall + "    - box: {center: [2.6, 1.5], size: [0.2, 3]}\n"),
         12, "robot.goal", "cannot be reached from the start"),
        ("w_route_through_wall", edited(last_wall, last_wall + "    - box: {center: [2, 1.5], size: [1, 0.2]}\n"),
         16, "humans[0].route[0]", "a's leg from \\(2, 0.6\\) to \\(2, 2.4\\) crosses a wall"),
    ]:
        path = c.file(name + ".yaml", text)
        c.case(name, 2, "warning: " + where(path, line, key) + rule, f"validate --strict {path}")
    c.case("cli_config_missing", 2, "no such scenario file", f"config {CASES}/absent.yaml --print")
    c.case("cli_sweep_no_out", 2, "--out: give the output folder", f"sweep {room}")
    c.case("cli_sweep_nothing", 2, "give one or more scenario files", "sweep --out {out}")
    c.case("cli_sweep_seeds_backwards", 2, "--seeds", f"sweep {room} --seeds 5-1 --out {{out}}")
    c.case("cli_sweep_seeds_text", 2, "--seeds", f"sweep {room} --seeds abc --out {{out}}")
    c.case("cli_sweep_planner_unknown", 2, "fast", f"sweep {room} --planner fast --out {{out}}")
    c.case("cli_sweep_grid_no_values", 2, "--grid", f"sweep {room} --grid robot.radius --out {{out}}")
    c.case("cli_sweep_grid_bad_value", 2, "robot.limits.max_forward", f"sweep {room} --grid robot.limits.max_forward=0.5,1e300 --out {{out}}")
    c.case("cli_sweep_shard_bad", 2, "--shard", f"sweep {room} --shard 3/2 --out {{out}}")
    c.case("cli_sweep_jobs_zero", 2, "--jobs", f"sweep {room} --jobs 0 --out {{out}}")
    c.case("cli_sweep_bad_scenario", 2, re.escape(f"{CASES}/s_dup_top.yaml") + ":16: name: key given twice",
           f"sweep {CASES}/s_dup_top.yaml --out {{out}}")
    c.case("cli_merge_nothing", 2, "", "sweep merge --out {out}")


def sweep_files(c):
    room = "room.yaml"
    cases = [
        ("w_syntax", "scenarios: [room.yaml\n", 2, "", "not valid YAML: end of sequence flow not found"),
        ("w_no_scenarios", "planners: [simple]\n", 1, "scenarios", "is required"),
        ("w_scenarios_empty", "scenarios: []\n", 1, "scenarios", "expected a list of scenario files"),
        ("w_scenarios_map", "scenarios: {a: 1}\n", 1, "scenarios", "expected a list of scenario files"),
        ("w_unknown_key", f"scenarios: [{room}]\nseed: 3\n", 2, "seed", "unknown key"),
        ("w_dup_key", f"scenarios: [{room}]\nscenarios: [{room}]\n", 2, "scenarios", "key given twice"),
        ("w_list_key", f"scenarios: [{room}]\n? [a]\n: 1\n", 2, "(top level)", "a key must be a plain name"),
        ("w_grid_list_key", f"scenarios: [{room}]\ngrid:\n  ? [a]\n  : [1]\n", 3, "grid", "a key must be a plain name"),
        ("w_grid_dup", f"scenarios: [{room}]\ngrid:\n  robot.radius: [0.3]\n  robot.radius: [0.4]\n", 4, "grid.robot.radius", "key given twice"),
        ("w_grid_empty", f"scenarios: [{room}]\ngrid:\n  robot.radius: []\n", 3, "grid.robot.radius", "expected a non-empty list"),
        ("w_seeds_map", f"scenarios: [{room}]\nseeds: {{a: 1}}\n", 2, "seeds", "expected seeds"),
        ("w_deep", f"scenarios: [{room}]\ngrid: " + "[" * 3000 + "]" * 3000 + "\n", 2, "", "nested more than 2000 levels deep"),
    ]
    for name, text, line, key, rule in cases:
        p = c.file(name + ".yaml", text)
        c.case(name, 2, "error: " + where(p, line, key) + rule, f"sweep --spec {p} --out {{out}}")
    c.case("w_missing", 2, "no such sweep file", f"sweep --spec {CASES}/absent.yaml --out {{out}}")


# A recorded person's track file (docs/recorded-tracks.md) behind the valid
# room: person a's start and route become `track: {file: NAME.csv}` (line 14).
# A row's error names the CSV file, its line and the column.
def track_files(c):
    def room(name, track="", rest=""):
        return edited("    start: [2.0, 0.6]\n    route: [[2.0, 2.4]]\n",
                      "    track: {file: " + name + ".csv" + track + "}\n" + rest)

    def csv_case(name, text, line, key, rule, track=""):
        csv = c.file(name + ".csv", text)
        path = c.file(name + ".yaml", room(name, track))
        c.case(name, 2, "error: " + where(csv, line, key) + rule, f"validate {path}")

    ok = "0,2.0,0.6\n2,2.0,2.4\n"
    csv_case("tr_bad_header", "t,x,y\n" + ok, 1, "header", "the columns time, x and y")
    csv_case("tr_header_twice", "time,x,y,x\n0,2,0.6,0\n2,2,2.4,0\n", 1, "header", "'x' is named twice")
    csv_case("tr_empty", "", 0, "header", "holds no header line")
    csv_case("tr_binary", "\x00\x01\x02\n\xff\xfe\n", 1, "header", "the columns time, x and y")
    csv_case("tr_header_only", "time,x,y\n", 0, "", "a track needs at least 2 rows, has 0")
    csv_case("tr_one_row", "# one person\ntime,x,y\n0,2.0,0.6\n", 0, "", "a track needs at least 2 rows, has 1")
    csv_case("tr_text_cell", "time,x,y\n0,2.0,0.6\n1,two,2.4\n", 3, "x", "expects a finite number, got 'two'")
    csv_case("tr_nan", "time,x,y\n0,2.0,0.6\n1,2.0,nan\n", 3, "y", "expects a finite number")
    csv_case("tr_inf_time", "time,x,y\n0,2.0,0.6\ninf,2.0,2.4\n", 3, "time", "expects a finite number")
    csv_case("tr_huge", "time,x,y\n0,2.0,0.6\n1,1e400,2.4\n", 3, "x", "expects a finite number")
    csv_case("tr_far", "time,x,y\n0,2.0,0.6\n1,2e6,2.4\n", 3, "x", "must be between")
    csv_case("tr_empty_cell", "time,x,y\n0,2.0,0.6\n1,,2.4\n", 3, "x", "expects a finite number, got ''")
    csv_case("tr_short_row", "time,x,y\n0,2.0,0.6\n1,2.0\n", 3, "row", "expects 3 cells like the header, got 2")
    csv_case("tr_same_time", "time,x,y\n0,2.0,0.6\n\n0,2.0,2.4\n", 4, "time", re.escape("times must increase strictly: 0 after 0 (line 2)"))
    csv_case("tr_backwards", "time,x,y\n1,2.0,0.6\n0.5,2.0,2.4\n", 3, "time", "times must increase strictly")
    two = "time,id,x,y\n0,1,2.0,0.6\n0,2,3.0,0.6\n2,1,2.0,2.4\n2,2,3.0,2.4\n"
    csv_case("tr_id_needed", two, 1, "id", "give track.id, one of: 1, 2")
    csv_case("tr_id_absent", two, 0, "id", "no row has the id '9'", track=", id: \"9\"")
    csv_case("tr_id_no_column", "time,x,y\n" + ok, 1, "id", "the file has no id column", track=", id: a")
    csv_case("tr_id_empty", "time,id,x,y\n0,,2.0,0.6\n", 2, "id", "expects an id")

    s = c.scenario
    s("tr_missing", room("tr_missing"), 14, "humans[0].track.file", "no such track file")
    c.file("tr_in_wall.csv", "time,x,y\n0,2.0,0.1\n2,2.0,2.4\n")
    s("tr_in_wall", room("tr_in_wall"), 14, "humans[0].track", "start on its track .* is inside a wall")
    c.file("tr_loop_open.csv", "time,x,y\n" + ok)
    s("tr_loop_open", room("tr_loop_open", ", loop: true"), 14, "humans[0].track.loop", "a looping track must end within 0.1 m")
    c.file("tr_with_route.csv", "time,x,y\n" + ok)
    s("tr_with_route", room("tr_with_route", rest="    route: [[2.0, 2.4]]\n"), 15, "humans[0].route", "a route or a track, not both")
    c.file("tr_other_start.csv", "time,x,y\n" + ok)
    s("tr_other_start", room("tr_other_start", rest="    start: [2.0, 1.0]\n"), 15, "humans[0].start", "starts on its track, at \\(2, 0.6\\)")
    c.file("tr_bad_key.csv", "time,x,y\n" + ok)
    s("tr_bad_key", room("tr_bad_key", ", speed: 2"), 14, "humans[0].track.speed", "unknown key")
    c.file("tr_negative_within.csv", "time,x,y\n" + ok)
    s("tr_negative_within", room("tr_negative_within", ", switch_to_social_force: {within: -1}"), 14,
      "humans[0].track.switch_to_social_force.within", "must be between 0 and 100")


def build():
    c = Corpus()
    scenario_structure(c)
    scenario_values(c)
    scenario_placement(c)
    set_overrides(c)
    map_yaml(c)
    images(c)
    pose_files(c)
    track_files(c)
    command_lines(c)
    sweep_files(c)
    return c


if __name__ == "__main__":
    corpus = build()
    if sys.argv[1:] == ["--check"]:
        sys.exit(corpus.check())
    corpus.write()
    print(f"wrote {len(corpus.rows)} cases into tests/corpus")
