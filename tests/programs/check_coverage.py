#!/usr/bin/env python3
"""Every shipped program has a smoke test (tests/programs/smoke.py), and
every smoke test is of a shipped program: compares the programs README.md
shows and examples/ builds with the tests ctest knows.

    check_coverage.py --source SOURCE_DIR --build BUILD_DIR --ctest CTEST

* each example program — `build/examples/NAME` in README.md, an
  examples/NAME.cpp (examples/CMakeLists.txt makes each one a program), an
  add_executable(NAME ...) in examples/CMakeLists.txt — needs the test
  programs.example_NAME, and each such test an example program;
* each command of README's "Command line" section needs as many tests
  programs.predgait_COMMAND[_...] as the section has lines for it
  (`convert` both ways: two);
* each problem or study file README runs (`build/predgait solve|study
  examples/.../NAME.json`) and each shipped problem file
  examples/problems/NAME.json needs programs.predgait_solve|study_NAME;
* every programs.* test is a case of smoke.py and the other way round, and
  carries the label programs or programs_slow.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SELF = "programs.every_program_has_a_smoke_test"


def registered_tests(ctest, build):
    """{name: labels} of every test ctest knows in BUILD."""
    p = subprocess.run([ctest, "--show-only=json-v1"], cwd=build, stdout=subprocess.PIPE, universal_newlines=True,
                       check=True)
    tests = {}
    for t in json.loads(p.stdout)["tests"]:
        labels = []
        for prop in t.get("properties", []):
            if prop["name"] == "LABELS":
                labels = prop["value"]
        tests[t["name"]] = labels
    return tests


def command_line_section(readme):
    m = re.search(r"^## Command line\n(.*?)^## ", readme, re.S | re.M)
    if not m:
        raise SystemExit("README.md has no section '## Command line'")
    return m.group(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--ctest", required=True)
    args = parser.parse_args()
    with open(os.path.join(args.source, "README.md")) as f:
        readme = f.read()
    with open(os.path.join(args.source, "examples", "CMakeLists.txt")) as f:
        examples_cmake = f.read()
    tests = registered_tests(args.ctest, args.build)
    programs = {name: labels for name, labels in tests.items() if name.startswith("programs.")}
    problems = []

    # Example programs.
    readme_examples = set(re.findall(r"build/examples/([A-Za-z0-9_]+)", readme))
    built = {os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(args.source, "examples", "*.cpp"))}
    built |= set(re.findall(r"add_executable\(\s*([A-Za-z0-9_]+)", examples_cmake))
    for name in sorted(readme_examples - built):
        problems.append("README.md runs build/examples/%s, which examples/ does not build" % name)
    for name in sorted(readme_examples | built):
        if "programs.example_" + name not in programs:
            problems.append("example program %s has no smoke test programs.example_%s" % (name, name))
    for test in sorted(programs):
        if test.startswith("programs.example_") and test[len("programs.example_"):] not in built:
            problems.append("%s: examples/ builds no program %s" % (test, test[len("programs.example_"):]))

    # predgait commands: as many tests as README's "Command line" has lines.
    lines = re.findall(r"^\s+predgait ([a-z][a-z-]*)", command_line_section(readme), re.M)
    verbs = {v: lines.count(v) for v in lines}
    for verb in re.findall(r"build/predgait ([a-z][a-z-]*)", readme):
        verbs.setdefault(verb, 1)
    for verb, count in sorted(verbs.items()):
        prefix = "programs.predgait_" + verb.replace("-", "_")
        have = [t for t in programs if t == prefix or t.startswith(prefix + "_")]
        if len(have) < count:
            problems.append("README.md shows `predgait %s` on %d line(s) but has %d smoke test(s) %s[_...]: %s"
                            % (verb, count, len(have), prefix, ", ".join(sorted(have)) or "none"))

    # The problem and study files README runs, and every shipped problem file.
    files = set(re.findall(r"build/predgait (solve|study) examples/\S*?([A-Za-z0-9_]+)\.json", readme))
    files |= {("solve", os.path.splitext(os.path.basename(p))[0])
              for p in glob.glob(os.path.join(args.source, "examples", "problems", "*.json"))}
    for verb, stem in sorted(files):
        if "programs.predgait_%s_%s" % (verb, stem) not in programs:
            problems.append("`predgait %s` of %s.json has no smoke test programs.predgait_%s_%s" % (verb, stem, verb, stem))

    # The tests and smoke.py's cases agree; every test is labelled.
    cases = subprocess.run([sys.executable, os.path.join(HERE, "smoke.py"), "--list"], stdout=subprocess.PIPE,
                           universal_newlines=True, check=True).stdout.split()
    for test in sorted(set(programs) - {SELF} - {"programs." + c for c in cases}):
        problems.append("%s is not a case of tests/programs/smoke.py" % test)
    for c in sorted({"programs." + c for c in cases} - set(programs)):
        problems.append("smoke.py case %s is not a ctest test (tests/programs/CMakeLists.txt)" % c[len("programs."):])
    for test, labels in sorted(programs.items()):
        if not {"programs", "programs_slow"} & set(labels):
            problems.append("%s is labelled %r, neither programs nor programs_slow" % (test, labels))

    print("%d example programs, %d predgait commands, %d problem and study files; %d programs.* tests"
          % (len(readme_examples | built), len(verbs), len(files), len(programs)))
    for p in problems:
        print("MISSING: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
