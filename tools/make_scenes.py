#!/usr/bin/python3
"""Writes the shipped scenes that are too long to keep by hand: courtyard and stack
(assets/scenes/*.json) and their replays (assets/replays/*.jsonl), and the stability suite's
named scenarios as scenes (crate_stack, box_pyramid, heavy_on_light, blast), laid out as
engine/physics/scenarios.cpp builds them. The files are data; this
script is only how they were made, so rerunning it reproduces them exactly.

    tools/make_scenes.py [--assets DIR]
"""
import argparse
import json
import math
import os
import random

TICK_HZ = 60


def obj(name, kind, source, voxel, pos, yaw=0.0, density=None):
    o = {"name": name, "kind": kind, "source": source, "voxel_size_m": voxel,
         "position_m": [round(p, 4) for p in pos]}
    if yaw:
        o["yaw_deg"] = yaw
    if density is not None:
        o["density_kg_m3"] = density
    return o


def fire(tick, src, dst, speed=300):
    return {"tick": tick, "fire": {"from": [round(v, 4) for v in src], "to": [round(v, 4) for v in dst], "speed": speed}}


def blast(tick, at, radius, impulse):
    return {"tick": tick, "blast": {"at": [round(v, 4) for v in at], "radius": radius, "impulse": impulse}}


def write_scene(assets, scene, events, seed):
    ticks = int(round(scene["duration_s"] * TICK_HZ))
    events.sort(key=lambda e: e["tick"])
    replay = os.path.join(assets, "replays", scene["name"] + ".jsonl")
    with open(replay, "w") as f:
        f.write(json.dumps({"rubble_replay": 1, "scene": scene["name"], "seed": seed, "tick_hz": TICK_HZ,
                            "ticks": ticks}) + "\n")
        for e in events:
            f.write(json.dumps(e) + "\n")
    scene["replay"] = "../replays/%s.jsonl" % scene["name"]
    path = os.path.join(assets, "scenes", scene["name"] + ".json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    print("make_scenes: wrote %s (%d objects) and %s (%d events)" % (path, len(scene["objects"]), replay, len(events)))


def courtyard(assets):
    rng = random.Random(11)
    objects = []
    # A brick building 128x72x96 voxels (5 cm): 6.4 x 3.6 x 4.8 m, three storeys, behind the yard.
    objects.append(obj("building", "wall", {"generator": "building", "dims": [128, 72, 96], "wall": 3, "storey": 24},
                       0.05, [-3.2, 0, -7.0], density=1800))
    # Four walls close the yard.
    for name, pos, yaw in (("wall west", [-5.2, 0, -2.0], 90), ("wall east", [5.0, 0, -2.0], 90),
                           ("wall south-west", [-5.2, 0, 3.0], 0), ("wall south-east", [0.6, 0, 3.0], 0)):
        objects.append(obj(name, "wall", {"generator": "brick_wall", "dims": [92, 40, 6]}, 0.05, pos, yaw, 1800))
    # Props: stacks of crates and rows of barrels in the yard, and the models.
    n = 0
    for row in range(4):
        for col in range(6):
            height = 2 + (row + col) % 2
            for k in range(height):
                n += 1
                objects.append(obj("crate %d" % n, "prop", {"generator": "crate", "size": 6}, 0.06,
                                   [-4.2 + col * 0.75, 0.001 + k * 0.361, -1.6 + row * 0.9],
                                   round(rng.uniform(-8, 8), 1), 500))
    b = 0
    for row in range(4):
        for col in range(10):
            b += 1
            objects.append(obj("barrel %d" % b, "prop", {"generator": "barrel", "size": 8, "height": 12}, 0.05,
                               [0.6 + col * 0.45, 0.001, -1.6 + row * 0.7], 0, 700))
    for i, x in enumerate((-1.0, 0.0)):
        objects.append(obj("knight %d" % (i + 1), "prop", {"vox": "vox/chr_knight.vox"}, 0.04, [x, 0.001, 1.6], -20 + 40 * i, 900))
        objects.append(obj("sword %d" % (i + 1), "prop", {"vox": "vox/chr_sword.vox"}, 0.04, [x + 0.6, 0.001, 2.1], 15, 900))
    # The teapot stands as a breakable statue: as a prop its 28K-voxel shell is about 2000 merged
    # boxes, which made physics.step 24 ms a frame here against 2.6 ms without it (50 frames).
    objects.append(obj("teapot", "wall", {"vox": "vox/teapot.vox"}, 0.012, [2.6, 0.0, 1.4], 10, 1200))
    scene = {
        "name": "courtyard",
        "description": "heavy destruction: a three-storey building, four walls, a teapot statue, %d props (crates, "
                       "barrels, knights, swords); 60 shots land within one second" % (n + b + 4),
        "duration_s": 6,
        "camera": {"target": [0, 1.2, -2.0], "radius_m": 6, "azimuth_deg": 20, "elevation_deg": 32, "distance_m": 12},
        "projectile": {"radius_m": 0.02, "mass_kg": 0.05, "crater_radius_m": 0.25, "penetration_m": 0.15},
        "objects": objects,
    }
    events = []
    guns = [(-2.0, 1.6, 9.0), (0.5, 1.6, 9.0), (3.0, 1.6, 9.0)]
    # One second of fire at the building's front (z = -2.2) and its windows: 60 shots, one a tick.
    for i in range(60):
        gun = guns[i % 3]
        aim = (-3.0 + 6.0 * rng.random(), 0.3 + 3.0 * rng.random(), -2.2)
        events.append(fire(60 + i, gun, aim))
    # Then the walls and the props, and three blasts in the yard.
    for i in range(30):
        gun = guns[i % 3]
        aim = (rng.uniform(-4.5, 4.5), rng.uniform(0.1, 1.0), rng.uniform(-1.6, 1.8))
        events.append(fire(150 + 4 * i, gun, aim))
    for t, at in ((200, (-3.0, 0.4, -1.0)), (240, (2.5, 0.4, -0.8)), (280, (0.0, 0.6, -2.3))):
        events.append(blast(t, at, 0.8, 500))
    write_scene(assets, scene, events, 11)


def stack(assets):
    objects = [obj("backstop", "wall", {"generator": "brick_wall", "dims": [120, 50, 6]}, 0.05, [-3.0, 0, -2.0], 0, 1800)]
    n = 0
    for t, x in enumerate((-2.0, -0.7, 0.6, 1.9)):
        for k in range(8):
            n += 1
            objects.append(obj("tower %d crate %d" % (t + 1, k + 1), "prop", {"generator": "crate", "size": 5}, 0.06,
                               [x, 0.001 + k * 0.301, 0.0], 0, 400))
    scene = {
        "name": "stack",
        "description": "four towers of eight crates to knock over, a brick wall behind them",
        "duration_s": 6,
        "camera": {"target": [0, 1.0, 0], "radius_m": 3, "azimuth_deg": 15, "elevation_deg": 12, "distance_m": 7.5},
        "objects": objects,
    }
    events = []
    gun = (0.0, 0.6, 6.0)
    for t, x in enumerate((-2.0, -0.7, 0.6, 1.9)):
        for k in range(3):
            events.append(fire(30 + 45 * t + 5 * k, gun, (x + 0.15, 0.12 + 0.3 * k, 0.15)))
    events.append(blast(240, (0.0, 0.3, 0.3), 0.7, 300))
    write_scene(assets, scene, events, 1)


def corner_of(centre, half, yaw_deg):
    """The low corner that puts a box of half extents `half`, turned `yaw_deg` about +y about
    its corner (as scenes place objects), with its centre at `centre`."""
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    hx, hy, hz = half
    return [centre[0] - (c * hx + s * hz), centre[1] - hy, centre[2] - (-s * hx + c * hz)]


def write_plain_scene(assets, scene):
    path = os.path.join(assets, "scenes", scene["name"] + ".json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    print("make_scenes: wrote %s (%d objects)" % (path, len(scene["objects"])))


def stability_scene(name, description, duration, camera, objects, settings=None):
    scene = {"name": name, "description": description, "duration_s": duration, "camera": camera, "objects": objects}
    if settings:
        scene["settings"] = settings
    return scene


def crate_stack(assets):
    # Case 1: ten 8^3 crates of 0.1 m voxels (0.8 m, 500 kg/m^3), each nudged by up to 1 mm and 0.5 deg.
    rng = random.Random(1)
    objects = []
    for i in range(10):
        centre = [rng.uniform(-0.001, 0.001), 0.8 * (i + 0.5), rng.uniform(-0.001, 0.001)]
        yaw = round(rng.uniform(-0.5, 0.5), 3)
        objects.append(obj("crate %d" % (i + 1), "prop", {"generator": "box", "dims": [8, 8, 8]}, 0.1,
                           corner_of(centre, (0.4, 0.4, 0.4), yaw), yaw, 500))
    write_plain_scene(assets, stability_scene(
        "crate_stack", "stability case 1: a tower of ten 0.8 m crates that must stand (top drift under 1 cm)", 10,
        {"target": [0, 4, 0], "radius_m": 4.5, "azimuth_deg": 25, "elevation_deg": 10, "distance_m": 14}, objects))


def box_pyramid(assets):
    # Case 2: a square pyramid of 15 layers of 2 m boxes (1240), flush layers, 1 mm gaps in a
    # layer, each nudged by up to 1 mm. Judged at 120 Hz, as the suite's slow test does.
    rng = random.Random(1)
    objects = []
    layers, size, gap = 15, 2.0, 0.001
    for layer in range(layers):
        n = layers - layer
        offset = -0.5 * (n - 1) * (size + gap)
        for j in range(n):
            for i in range(n):
                centre = [offset + i * (size + gap) + rng.uniform(-0.001, 0.001), size * (layer + 0.5),
                          offset + j * (size + gap) + rng.uniform(-0.001, 0.001)]
                objects.append(obj("box %d.%d.%d" % (layer + 1, j + 1, i + 1), "prop",
                                   {"generator": "box", "dims": [2, 2, 2]}, 1.0,
                                   corner_of(centre, (1.0, 1.0, 1.0), 0.0), 0, 1))
    write_plain_scene(assets, stability_scene(
        "box_pyramid", "stability case 2: Bullet's 15-layer pyramid of 1240 2 m boxes, which must stand "
        "(top drop under 1 cm, no box moves 5 cm); physics at 120 Hz", 10,
        {"target": [0, 12, 0], "radius_m": 18, "azimuth_deg": 30, "elevation_deg": 15, "distance_m": 60},
        objects, {"physics": {"rate_hz": 120}}))


def heavy_on_light(assets):
    # Case 3: a light 0.4 m crate (100 kg/m^3) under one 100 times as heavy, nudged by 1 mm and 0.5 deg.
    rng = random.Random(1)
    objects = [obj("light crate", "prop", {"generator": "box", "dims": [4, 4, 4]}, 0.1,
                   corner_of([0, 0.2, 0], (0.2, 0.2, 0.2), 0.0), 0, 100)]
    centre = [rng.uniform(-0.001, 0.001), 0.6, rng.uniform(-0.001, 0.001)]
    yaw = round(rng.uniform(-0.5, 0.5), 3)
    objects.append(obj("heavy crate", "prop", {"generator": "box", "dims": [4, 4, 4]}, 0.1,
                       corner_of(centre, (0.2, 0.2, 0.2), yaw), yaw, 10000))
    write_plain_scene(assets, stability_scene(
        "heavy_on_light", "stability case 3: a crate 100 times heavier on a light one (no sinking in, "
        "lateral drift under 1 cm)", 4,
        {"target": [0, 0.4, 0], "radius_m": 0.6, "azimuth_deg": 30, "elevation_deg": 15, "distance_m": 2.5}, objects))


def blast_scene(assets):
    # Case 7: 300 debris pieces (1 to 4 voxels of 5 cm per axis, 800 kg/m^3) on a loose 0.25 m
    # lattice around (0, 1.5, 0), sent outward at 10..30 m/s.
    rng = random.Random(1)
    count, pitch, centre = 300, 0.25, (0.0, 1.5, 0.0)
    side = int(math.ceil(count ** (1.0 / 3.0)))
    objects = []
    for made in range(count):
        i, j, k = made % side, (made // side) % side, made // (side * side)
        p = [centre[a] + ([i, j, k][a] - 0.5 * (side - 1)) * pitch for a in range(3)]
        dims = [rng.randint(1, 4) for _ in range(3)]
        d = [p[a] - centre[a] + rng.uniform(-0.1, 0.1) for a in range(3)]
        length = math.sqrt(sum(x * x for x in d))
        d = [0.0, 1.0, 0.0] if length < 1e-6 else [x / length for x in d]
        speed = rng.uniform(10.0, 30.0)
        o = obj("debris %d" % (made + 1), "prop", {"generator": "box", "dims": dims}, 0.05,
                [p[a] - dims[a] * 0.025 for a in range(3)], 0, 800)
        o["velocity_mps"] = [round(x * speed, 4) for x in d]
        objects.append(o)
    write_plain_scene(assets, stability_scene(
        "blast", "stability case 7: 300 debris pieces thrown outward at 10-30 m/s (no NaN, nothing through "
        "the floor)", 3,
        {"target": [0, 1, 0], "radius_m": 6, "azimuth_deg": 20, "elevation_deg": 25, "distance_m": 24}, objects))


def write_events(assets, name, ticks, events):
    """A hand-written replay (events only): `tools/record_replays` adds its checks."""
    events.sort(key=lambda e: e["tick"])
    path = os.path.join(assets, "replays", name + ".jsonl")
    with open(path, "w") as f:
        f.write(json.dumps({"rubble_replay": 1, "scene": name, "seed": 1, "tick_hz": TICK_HZ, "ticks": ticks}) + "\n")
        for e in events:
            f.write(json.dumps(e) + "\n")
    print("make_scenes: wrote %s (%d events)" % (path, len(events)))


def orbit(tick, target, radius, azimuth, elevation, distance):
    return {"tick": tick, "camera": {"target": target, "radius_m": radius, "azimuth_deg": azimuth,
                                     "elevation_deg": elevation, "distance_m": distance}}


def viewer_replay(assets):
    # The study's deformation: the brain clipped along x, 5 % more every 20 ticks up to 60 %,
    # the camera turning slowly round it.
    events = [{"tick": 20 * (k + 1), "clip": {"object": "brain", "axis": "x", "percent": 5 * (k + 1)}} for k in range(12)]
    events += [orbit(10 * k, [0.985, 1.165, 0.945], 1.8, 35 + 2 * k, 20, 3.6) for k in range(1, 27)]
    write_events(assets, "viewer", 270, events)


def study_replay(assets):
    # Each of the study's three data sets clipped along x in turn, 10 % steps.
    events = []
    for i, name in enumerate(("nucleon", "fuel", "bonsai")):
        for k in range(5):
            events.append({"tick": 10 + 60 * i + 10 * k, "clip": {"object": name, "axis": "x", "percent": 10 * (k + 1)}})
    write_events(assets, "study", 200, events)


def gallery_replay(assets):
    # Nothing moves: a turn of the camera round the three models.
    write_events(assets, "gallery", 240, [orbit(6 * k, [0, 1, 0], 3, 30 + 9 * k, 20, 5.4) for k in range(1, 40)])


def stability_replays(assets):
    # The stability scenes play without events: their replays are their checks, so a change
    # to the physics shows as a hash that no longer matches. The pyramid's is short (1240 bodies).
    for name, ticks in (("crate_stack", 600), ("box_pyramid", 120), ("heavy_on_light", 240), ("blast", 180)):
        write_events(assets, name, ticks, [])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--assets", default=os.path.join(here, "..", "assets"))
    args = parser.parse_args()
    for sub in ("scenes", "replays"):
        os.makedirs(os.path.join(args.assets, sub), exist_ok=True)
    courtyard(args.assets)
    stack(args.assets)
    crate_stack(args.assets)
    box_pyramid(args.assets)
    heavy_on_light(args.assets)
    blast_scene(args.assets)
    viewer_replay(args.assets)
    study_replay(args.assets)
    gallery_replay(args.assets)
    stability_replays(args.assets)


if __name__ == "__main__":
    main()
