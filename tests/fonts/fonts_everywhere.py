#!/usr/bin/env python3
"""ctest fonts.everywhere: every test labelled ui, render or cli runs with the suite's own fonts
(FONTCONFIG_FILE of tests/fonts/test_fonts.cmake), so that a test added later without them fails
here rather than on a machine with other fonts. Reads `ctest --show-only=json-v1`.
Usage: fonts_everywhere.py CTEST BUILD_DIR FONTCONFIG_FILE"""
import json
import subprocess
import sys

ctest, build, fontconfig = sys.argv[1:4]
listing = json.loads(subprocess.run([ctest, "--show-only=json-v1"], cwd=build, check=True,
                                    capture_output=True, text=True).stdout)
checked, missing = 0, []
for t in listing["tests"]:
    props = {p["name"]: p["value"] for p in t.get("properties", [])}
    if not set(props.get("LABELS", [])) & {"ui", "render", "cli"}:
        continue
    checked += 1
    if "FONTCONFIG_FILE=" + fontconfig not in props.get("ENVIRONMENT", []):
        missing.append(t["name"])
if missing:
    sys.exit("tests without the suite's fonts (end their CMakeLists.txt with vizir_use_test_fonts()): "
             + ", ".join(missing))
if checked < 50:
    sys.exit(f"only {checked} ui/render/cli tests found: the listing was not read right")
print(f"ok: {checked} ui, render and cli tests use {fontconfig}")
