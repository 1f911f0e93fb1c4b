#!/usr/bin/env python3
"""Checks the rooms of docs/architecture.md against the build and the sources.

usage: check_architecture.py DOC SRC_DIR LINKS_FILE

LINKS_FILE is written by framework/CMakeLists.txt: one line per room, "room<TAB>target<TAB>"
and the target's LINK_LIBRARIES separated by ";". Fails (exit 1, one line per finding) when
- the rooms of the table and the rooms CMake defines differ;
- a target links other rooms than the table's "may use" column, or an outside library the
  "libraries" column does not name;
- a source file includes a header of a room that its room cannot reach, includes TOML++,
  Cairo or CLI11 where its room does not link them, or reaches past its folder ("../");
- the engine rooms reach TOML++ or Cairo, or a room below draw reaches Cairo.
"""
import re
import sys
from pathlib import Path

# Outside libraries as the table names them, from the CMake target names.
LIBRARIES = {
    "millsim::plugin_api": "plugin API",
    "millsim_plugin_api": "plugin API",
    "Eigen3::Eigen": "Eigen",
    "tomlplusplus::tomlplusplus": "TOML++",
    "PkgConfig::CAIRO": "Cairo",
    "SUNDIALS::cvode": "CVODE",
    "SUNDIALS::nvecserial": "CVODE",
    "MPI::MPI_CXX": "MPI",
    "CLI11::CLI11": "CLI11",
    "fmt::fmt": "fmt",
    "Boost::filesystem": "Boost",
    "Boost::headers": "Boost",
    "dl": "dl",
}
IGNORED = {"millsim_warnings", ""}
# Headers that need the library linked (a system include path may hold them all).
HEADER_LIBRARY = {"toml++/": "TOML++", "cairo": "Cairo", "CLI/": "CLI11"}
ENGINE = {"core", "core3d", "plugins", "stats", "io"}


def read_table(doc):
    rooms = {}
    for line in Path(doc).read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 5 or not re.fullmatch(r"`millsim(_\w+)?`", cells[1]):
            continue
        split = lambda s: {x.strip() for x in s.split(",") if x.strip()}
        rooms[cells[0]] = {"target": cells[1].strip("`"), "uses": split(cells[3]),
                           "libraries": split(cells[4])}
    return rooms


def read_links(path):
    links = {}
    for line in Path(path).read_text().splitlines():
        if line.strip():
            room, target, libs = (line.split("\t") + ["", ""])[:3]
            links[room] = {"target": target, "libs": [l for l in libs.split(";") if l]}
    return links


def closure(rooms, room, key):
    seen, todo = set(), [room]
    while todo:
        r = todo.pop()
        for u in rooms.get(r, {}).get(key, ()):
            if u not in seen:
                seen.add(u)
                todo.append(u)
    return seen


def main(doc, src, links_file):
    problems = []
    table = read_table(doc)
    links = read_links(links_file)
    if set(table) != set(links):
        problems.append(f"{doc}: rooms {sorted(table)} but CMake defines {sorted(links)}")
    target_room = {v["target"]: k for k, v in links.items()}
    built = {}
    for room, entry in links.items():
        uses, libraries = set(), set()
        for lib in entry["libs"]:
            if lib in target_room:
                uses.add(target_room[lib])
            elif lib in LIBRARIES:
                libraries.add(LIBRARIES[lib])
            elif lib not in IGNORED:
                problems.append(f"{entry['target']} links {lib}, which {doc} does not know")
        built[room] = {"uses": uses, "libraries": libraries}
        if room not in table:
            continue
        if table[room]["target"] != entry["target"]:
            problems.append(f"{doc}: room {room} is target {entry['target']}, "
                            f"not {table[room]['target']}")
        if uses != table[room]["uses"]:
            problems.append(f"{entry['target']} links rooms {sorted(uses)}; {doc} says "
                            f"{sorted(table[room]['uses'])}")
        if extra := libraries - table[room]["libraries"]:
            problems.append(f"{entry['target']} links {sorted(extra)}, not allowed by {doc}")

    def reach(room):  # rooms and libraries a room reaches through the build
        below = closure(built, room, "uses")
        libs = set(built[room]["libraries"])
        for r in below:
            libs |= built[r]["libraries"]
        return below, libs

    above_draw = {r for r in built if "draw" in closure(built, r, "uses")}
    for room in built:
        below, libs = reach(room)
        if room in ENGINE and libs & {"TOML++", "Cairo"}:
            problems.append(f"engine room {room} reaches {sorted(libs & {'TOML++', 'Cairo'})}")
        if room != "draw" and room not in above_draw and "Cairo" in libs:
            problems.append(f"room {room} reaches Cairo but does not use draw")

    for room in built:
        below, libs = reach(room)
        folder = Path(src) / room
        for file in sorted(folder.glob("*.[ch]pp")) if folder.is_dir() else []:
            for n, line in enumerate(file.read_text().splitlines(), 1):
                m = re.match(r'\s*#\s*include\s*([<"])([^>"]+)[>"]', line)
                if not m:
                    continue
                name = m.group(2)
                where = f"{file}:{n}"
                if m.group(1) == '"':
                    if ".." in Path(name).parts:
                        problems.append(f"{where}: {name} reaches past its folder")
                    elif "/" in name and name.split("/")[0] != room \
                            and name.split("/")[0] not in below:
                        problems.append(f"{where}: room {room} may not include {name}")
                for prefix, lib in HEADER_LIBRARY.items():
                    if name.startswith(prefix) and lib not in libs:
                        problems.append(f"{where}: room {room} does not link {lib} ({name})")

    for p in problems:
        print(p)
    if not problems:
        print(f"{len(links)} rooms agree with {doc}")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
