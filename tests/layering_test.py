#!/usr/bin/env python3
"""No include in engine/ or game/ goes up the stack (docs/architecture.md draws it).

Each module of engine/ and each room of game/ names the ones it builds on; it may include
those and whatever they build on, nothing else. In game/ every include of a project header
names its room ("replay/replay_run.hpp"), as engine's name their module ("rubble/octree/...").
Usage: layering_test.py SOURCE_DIR. Prints every include that breaks a rule; exits 1 if any.
"""
import pathlib
import re
import sys

# What each module or room builds on, directly. Engine: core <- voxel <- {octree, physics},
# octree <- render <- ui. Game: scenes <- {runtime, perception, cli} <- replay <- bench <- modes.
BUILDS_ON = {
    "core": [],
    "voxel": ["core"],
    "octree": ["voxel"],
    "physics": ["voxel"],
    "render": ["octree"],
    "ui": ["render"],
    "scenes": ["voxel"],
    "runtime": ["scenes", "physics", "render"],
    "perception": ["scenes"],
    "cli": ["scenes", "octree"],
    "replay": ["runtime", "perception", "cli"],
    "bench": ["replay"],
    "modes": ["bench", "ui"],
}
ENGINE = {"core", "voxel", "octree", "physics", "render", "ui"}
GAME = set(BUILDS_ON) - ENGINE


def below(name, seen=None):
    """Every module or room `name` may include: what it builds on, and what those build on."""
    seen = set() if seen is None else seen
    for dep in BUILDS_ON[name]:
        if dep not in seen:
            seen.add(dep)
            below(dep, seen)
    return seen


INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def target_of(path):
    """The module or room an included path names, or None for a system or local header."""
    parts = path.split("/")
    if len(parts) >= 3 and parts[0] == "rubble" and parts[1] in ENGINE:
        return parts[1]
    if len(parts) >= 2 and parts[0] in GAME:
        return parts[0]
    return None


def main(root):
    root = pathlib.Path(root)
    problems = []
    checked = 0
    for top in ("engine", "game"):
        for f in sorted((root / top).rglob("*")):
            if f.suffix not in (".cpp", ".hpp"):
                continue
            owner = f.relative_to(root / top).parts[0]
            if owner not in BUILDS_ON:
                problems.append(f"{f.relative_to(root)}: in no module or room of the stack")
                continue
            allowed = below(owner) | {owner}
            for quote, inc in INCLUDE.findall(f.read_text(encoding="utf-8")):
                checked += 1
                tgt = target_of(inc)
                if tgt is None:
                    # A game header included without its room: the rule is that includes name it.
                    if top == "game" and quote == '"' and "/" not in inc:
                        problems.append(f"{f.relative_to(root)}: #include \"{inc}\" does not name its room")
                    continue
                if tgt not in allowed:
                    problems.append(f"{f.relative_to(root)}: {owner} includes {inc} ({tgt} is not below {owner})")
    for p in problems:
        print(p)
    print(f"layering: {checked} includes checked, {len(problems)} break the stack")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: layering_test.py SOURCE_DIR")
    sys.exit(main(sys.argv[1]))
