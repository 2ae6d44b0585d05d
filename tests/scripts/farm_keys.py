#!/usr/bin/python3
"""farm/README.md's key tables and farm/moorfarm.schema.json against the key table (src/io/Keys.cpp).

    tests/scripts/farm_keys.py MOORFARM [--write]

Each region of farm/README.md between `<!-- keys: SECTION ... -->` and `<!-- /keys -->` must be
what `moorfarm keys SECTION ...` prints, and farm/moorfarm.schema.json what `moorfarm keys
--schema` prints (and valid JSON). Without --write a stale region or schema is an error (exit 1)
that names it and the command that brings it up to date; with --write they are rewritten.
"""
import glob
import json
import os
import re
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
README = os.path.join(ROOT, "farm", "README.md")
SCHEMA = os.path.join(ROOT, "farm", "moorfarm.schema.json")
REGION = re.compile(r"(<!-- keys: ([a-zA-Z_. \[\]]+) -->\n)(.*?)(<!-- /keys -->)", re.S)


def keys(exe, *args):
    return subprocess.run([exe, "keys", *args], check=True, capture_output=True, text=True).stdout


def validate(schema):
    """The schema holds every shipped farm and config, and refuses what the reader refuses (a
    number out of range, an unknown key in a tabled section or at the top, a wrong choice).
    Returns how many files it checked; without python3-jsonschema, none (said so)."""
    try:
        import jsonschema
        import yaml
    except ImportError as e:
        print(f"schema not checked against the farm files ({e}: apt-get install python3-jsonschema python3-yaml)")
        return 0
    class Yaml12(yaml.SafeLoader):
        """YAML 1.2's numbers (7.536e8 and 1e6 are floats, as yaml-cpp and editors read them;
        PyYAML's YAML 1.1 reads them as strings)."""

    Yaml12.add_implicit_resolver(
        "tag:yaml.org,2002:float",
        re.compile(r"^[-+]?(?:[0-9][0-9_]*\.[0-9_]*(?:[eE][-+]?[0-9]+)?|[0-9][0-9_]*[eE][-+]?[0-9]+|\.[0-9_]+(?:[eE][-+]?[0-9]+)?)$"),
        list("-+0123456789."))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    files = sorted(glob.glob(os.path.join(ROOT, "farm", "*.yaml")) + glob.glob(os.path.join(ROOT, "configs", "*.yaml")))
    for path in files:
        errors = list(validator.iter_errors(yaml.load(open(path), Loader=Yaml12)))
        if errors:
            sys.exit(f"{os.path.relpath(path, ROOT)}: the schema refuses it: {errors[0].message}")
    for bad in ({"solver": {"cfl": 20}}, {"solver": {"bogus": 1}}, {"bogus": 1}, {"solver": {"scheme": "rk5"}},
                {"statics": {"max_iterations": 0.5}}, {"output": {"points": "yes"}}, {"breaking": {"scale": 0}},
                {"line_types": {"c": {"diameter": 0.1, "mass_per_length": 10}}},  # no EA
                {"line_types": {"c": {"diameter": 0.1, "mass_per_length": 10, "EA": [[0, 0]]}}},  # one row
                {"line_types": {"c": {"diameter": 0.1, "mass_per_length": 10, "EA": 1e8, "Cd": -1}}},
                {"rod_types": {"r": {"diameter": 1, "mass_per_length": 10, "CdX": 1}}},
                {"layout": [{"grid": {"template": "t", "spacing": [1, 1], "rows": 0}}]},
                {"layout": [{"name": "P1"}]},  # no template
                {"layout": [{"name": "P1", "template": "t", "grid": {"template": "t", "spacing": [1, 1]}}]}):
        if validator.is_valid(bad):
            sys.exit(f"the schema accepts {bad}, which the reader refuses")
    return len(files)


def main():
    exe, write = sys.argv[1], "--write" in sys.argv[2:]
    text = open(README).read()
    stale = []

    def region(m):
        sections = m.group(2).split()
        want = keys(exe, *sections)
        if m.group(3) != want:
            stale.append(f"farm/README.md, the table of {' '.join(sections)}")
        return m.group(1) + want + m.group(4)

    new_text, n = REGION.subn(region, text)
    if n == 0:
        sys.exit("farm/README.md has no <!-- keys: ... --> region")
    schema = keys(exe, "--schema")
    checked = validate(json.loads(schema))
    if not os.path.exists(SCHEMA) or open(SCHEMA).read() != schema:
        stale.append("farm/moorfarm.schema.json")
    if write:
        open(README, "w").write(new_text)
        open(SCHEMA, "w").write(schema)
        print(f"wrote {n} key tables and the schema" + (f" ({len(stale)} were stale)" if stale else ""))
        return
    if stale:
        sys.exit("stale, generated from src/io/Keys.cpp: " + "; ".join(stale) +
                 f"\nbring them up to date with: tests/scripts/farm_keys.py {exe} --write")
    print(f"{n} key tables and the schema are current; the schema holds {checked} farm and config files")


main()
