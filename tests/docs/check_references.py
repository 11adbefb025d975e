#!/usr/bin/env python3
"""The documents the code cites are the repository's own (ctest docs.references).

Scans the source tree's code, CMake, script and data files (not doc/, not build trees) and
fails when one
  - names an "issue N" (say what is meant instead: the issue tracker is not the repository);
  - cites a Markdown document that is not in doc/ (the shared spec and design notes by their
    bare names, ...), except README.md and the shared CCSDS data's SOURCE.md;
  - cites doc/NAME.md that does not exist, or a section "doc/NAME.md §N.M" that NAME.md has no
    heading for ("## N." or "### N.M ...").
It also checks that every relative link in README.md and doc/*.md to a .md file resolves, with
its #anchor when given (GitHub's heading slugs).

usage: check_references.py SOURCE_DIR        check the tree
       check_references.py --self-test       plant each kind of fault in a scratch tree and
                                             check that every one is reported
Python standard library only.
"""
import os
import re
import sys
import tempfile

CODE_EXTENSIONS = (".cpp", ".hpp", ".h", ".c", ".txt", ".cmake", ".sh", ".py", ".json", ".in",
                   ".qrc", ".ui")
SKIP_DIRS = {".git", "doc", "out", "node_modules", "__pycache__"}
# Documents outside doc/ that code may name: the top-level README and the description of the
# shared CCSDS test data (../shared/data/ccsds/SOURCE.md), which tests read in place.
ALLOWED_OUTSIDE_DOC = {"README.md", "SOURCE.md"}

ISSUE_RE = re.compile(r"\b[Ii]ssues?\s*#?\s*\d+")
MD_RE = re.compile(r"(?<![A-Za-z0-9_./-])([A-Za-z0-9_][A-Za-z0-9_./-]*\.md)\b(\s*§\s*(\d+(?:\.\d+)*))?")
HEADING_RE = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
LINK_RE = re.compile(r"\]\(([^)\s]+\.md)(#[^)\s]*)?\)")


def is_build_tree(path):
    return os.path.exists(os.path.join(path, "CMakeCache.txt"))


def code_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames
                             if d not in SKIP_DIRS and not is_build_tree(os.path.join(dirpath, d)))
        rel_dir = os.path.relpath(dirpath, root)
        for name in sorted(filenames):
            if name.endswith(CODE_EXTENSIONS) or rel_dir.split(os.sep)[0] == ".ci":
                yield os.path.join(dirpath, name)


def headings(md_path):
    """Section numbers ("2", "2.9") and GitHub anchors of a Markdown file's headings."""
    numbers, anchors = set(), set()
    in_fence = False
    with open(md_path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                in_fence = not in_fence
                continue
            m = None if in_fence else HEADING_RE.match(line)
            if not m:
                continue
            text = m.group(2)
            num = re.match(r"(\d+(?:\.\d+)*)\.?(\s|$)", text)
            if num:
                numbers.add(num.group(1))
            slug = re.sub(r"[^\w\- ]", "", text.lower()).replace(" ", "-")
            anchors.add(slug)
    return numbers, anchors


def check(root):
    problems = []
    doc_dir = os.path.join(root, "doc")
    cache = {}

    def doc_headings(name):
        if name not in cache:
            cache[name] = headings(os.path.join(doc_dir, name))
        return cache[name]

    for path in code_files(root):
        rel = os.path.relpath(path, root)
        if os.path.samefile(path, __file__):
            continue  # this checker quotes the patterns it looks for
        try:
            with open(path, encoding="utf-8") as f:
                lines = f.readlines()
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(lines, 1):
            where = "%s:%d" % (rel, n)
            for m in ISSUE_RE.finditer(line):
                problems.append('%s: "%s": say what is meant, not the issue number' % (where, m.group(0)))
            for m in MD_RE.finditer(line):
                doc, section = m.group(1), m.group(3)
                if doc.startswith("doc/") and doc.count("/") == 1:
                    name = doc[4:]
                    if not os.path.isfile(os.path.join(doc_dir, name)):
                        problems.append("%s: %s does not exist" % (where, doc))
                    elif section and section not in doc_headings(name)[0]:
                        problems.append("%s: %s has no section §%s" % (where, doc, section))
                elif os.path.basename(doc) not in ALLOWED_OUTSIDE_DOC or "/" in doc.replace("../shared/data/ccsds/", ""):
                    problems.append("%s: cites %s, which is not in doc/" % (where, doc))

    md_files = [os.path.join(root, "README.md")]
    if os.path.isdir(doc_dir):
        md_files += [os.path.join(doc_dir, f) for f in sorted(os.listdir(doc_dir)) if f.endswith(".md")]
    for md in md_files:
        if not os.path.isfile(md):
            continue
        rel = os.path.relpath(md, root)
        with open(md, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                for m in LINK_RE.finditer(line):
                    target, anchor = m.group(1), m.group(2)
                    if re.match(r"[a-z]+://", target):
                        continue
                    tpath = os.path.normpath(os.path.join(os.path.dirname(md), target))
                    if not os.path.isfile(tpath):
                        problems.append("%s:%d: link to %s: no such file" % (rel, n, target))
                    elif anchor and anchor[1:] not in headings(tpath)[1]:
                        problems.append("%s:%d: link to %s%s: no such heading" % (rel, n, target, anchor))
    return problems


def self_test():
    """Every kind of fault, planted once, must be reported; the clean part must not be."""
    # The planted faults are assembled from pieces, so that this file does not match them itself.
    md, issue = ".md", "ssue "
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "doc"))
        os.makedirs(os.path.join(root, "core"))
        with open(os.path.join(root, "doc", "models" + md), "w", encoding="utf-8") as f:
            f.write("# Models\n## 1. Frames\n### 1.2 Angles\n```\n## 9. not a heading\n```\n")
        with open(os.path.join(root, "README.md"), "w", encoding="utf-8") as f:
            f.write("[ok](doc/models.md#12-angles) [bad](doc/models.md#3-nothing) [gone](doc/x.md)\n")
        with open(os.path.join(root, "core", "a.hpp"), "w", encoding="utf-8") as f:
            f.write("// fine: doc/models.md §1.2, doc/models.md §1, README.md, SOURCE.md\n"
                    "// bad 1: as i" + issue + "12 says\n"
                    "// bad 2: see I" + issue + "#3\n"
                    "// bad 3: the columns of interfaces" + md + "\n"
                    "// bad 4: spec/models" + md + " §2\n"
                    "// bad 5: doc/formats.md\n"
                    "// bad 6: doc/models.md §9\n")
        with open(os.path.join(root, "core", "CMakeLists.txt"), "w", encoding="utf-8") as f:
            f.write("# bad 7: rendering" + md + "\n")
        os.makedirs(os.path.join(root, "build"))
        with open(os.path.join(root, "build", "CMakeCache.txt"), "w") as f:
            f.write("")
        with open(os.path.join(root, "build", "skipped.hpp"), "w") as f:
            f.write("// i" + issue + "99 in a build tree is not the source\n")
        problems = check(root)
    expected = ["core/a.hpp:2:", "core/a.hpp:3:", "core/a.hpp:4:", "core/a.hpp:5:", "core/a.hpp:6:",
                "core/a.hpp:7:", "core/CMakeLists.txt:1:", "README.md:1: link to doc/models.md#3-nothing",
                "README.md:1: link to doc/x.md"]
    failures = [e for e in expected if not any(p.startswith(e) for p in problems)]
    unexpected = [p for p in problems if not any(p.startswith(e) for e in expected)]
    for e in failures:
        print("self-test: NOT reported: " + e)
    for p in unexpected:
        print("self-test: reported wrongly: " + p)
    if failures or unexpected:
        return 1
    print("self-test: all %d planted faults reported, nothing else" % len(expected))
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print(__doc__)
        return 2
    problems = check(os.path.abspath(argv[1]))
    for p in problems:
        print(p)
    if problems:
        print("%d reference problem(s)" % len(problems))
        return 1
    print("references: every cited document is in doc/ and every doc/ reference resolves")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
