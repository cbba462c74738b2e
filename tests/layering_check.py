#!/usr/bin/env python3
"""The rooms of core/experiment/ include one way only: spec <- plan <- run <- report <- score
(docs/architecture.md). A room's files may include headers of its own room and of those below it,
never of one above; occam_core (core/ outside experiment/, cli/, jobs/, cluster/ and python/, and cameras/)
includes no room at all; jobs/, cluster/ and python/ no room above the one their library links. Each
include against that direction is printed as '<file>:<line>: ...' and the check fails."""
import pathlib
import re
import sys

ROOMS = ["spec", "plan", "run", "report", "score"]
# The highest room each library above occam_core links (core/CMakeLists.txt).
CALLERS = {"core/jobs": "spec", "core/cluster": "plan", "core/python": "run"}
# Folders that build no library of their own below the rooms: the executable, the rooms, the
# callers.
NOT_CORE = {"core/cli", "core/experiment", *CALLERS}
INCLUDE = re.compile(r'^\s*#\s*include\s*"experiment/([^"]*)"')


def sources(folder):
    return sorted(p for p in folder.rglob("*") if p.suffix in (".h", ".cpp") and p.is_file())


def room_includes(path):
    """(line number, included path, its room or None) for each experiment include of `path`."""
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        match = INCLUDE.match(line)
        if match:
            included = match.group(1)
            room = included.split("/")[0] if "/" in included else None
            yield number, "experiment/" + included, room if room in ROOMS else None


def check_file(root, path, highest):
    """The problems of one file that may include rooms up to `highest` (None: no room)."""
    allowed = ROOMS[: ROOMS.index(highest) + 1] if highest else []
    name = path.relative_to(root).as_posix()
    errors = []
    for number, included, room in room_includes(path):
        if room is None:
            errors.append(f"{name}:{number}: includes {included}, which is in no room of "
                          f"core/experiment/ (expected experiment/<room>/<file>, <room> one of "
                          f"{', '.join(ROOMS)})")
        elif not highest:
            errors.append(f"{name}:{number}: includes {included} of room {room}, but occam_core "
                          f"is below every room (expected no experiment header)")
        elif room not in allowed:
            errors.append(f"{name}:{number}: includes {included} of room {room}, above room "
                          f"{highest}, the highest its library links (expected only "
                          f"{', '.join(allowed)})")
    return errors


def check(root):
    """The problems found, and how many files were read."""
    errors, count = [], 0
    experiment = root / "core" / "experiment"
    for path in sources(experiment):
        count += 1
        room = path.relative_to(experiment).parts[0]
        if room not in ROOMS or len(path.relative_to(experiment).parts) != 2:
            errors.append(f"{path.relative_to(root).as_posix()}:1: lies in no room of "
                          f"core/experiment/ (expected core/experiment/<room>/, <room> one of "
                          f"{', '.join(ROOMS)})")
            continue
        errors += check_file(root, path, room)
    for folder, highest in CALLERS.items():
        for path in sources(root / folder):
            count += 1
            errors += check_file(root, path, highest)
    core = [p for p in (root / "core").iterdir() if p.is_dir()
            and p.relative_to(root).as_posix() not in NOT_CORE]
    for folder in core + [root / "cameras"]:
        for path in sources(folder):
            count += 1
            errors += check_file(root, path, None)
    return errors, count


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    errors, count = check(root)
    for e in errors:
        print(e)
    if errors:
        print(f"{len(errors)} includes against the rooms' direction "
              f"({' <- '.join(ROOMS)}), in {count} files")
        return 1
    print(f"{count} files include the rooms one way: {' <- '.join(ROOMS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
