"""Docs a newcomer can trust: every relative link in README.md, docs/ and
*/README.md resolves (the file, and a #section to a heading of it), and
docs/cli.md names every subcommand `tac2motion --help` lists.
Run: T2M_BIN=build/apps/tac2motion /usr/bin/python3 -m unittest doc_links_test
"""
import glob
import os
import re
import subprocess
import unittest

ROOT = os.environ.get("T2M_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
CODE = re.compile(r"```.*?```", re.S)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped,
    spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    with open(path) as f:
        text = CODE.sub("", f.read())
    return {slug(m.group(1)) for m in re.finditer(r"^#+ +(.+)$", text, re.M)}


def doc_files():
    files = [os.path.join(ROOT, "README.md")]
    files += glob.glob(os.path.join(ROOT, "docs", "**", "*.md"), recursive=True)
    files += glob.glob(os.path.join(ROOT, "*", "README.md"))
    return sorted(f for f in set(files) if os.path.isfile(f))


def broken_links(path):
    """(link, why) for every relative link of `path` that does not resolve."""
    with open(path) as f:
        text = CODE.sub("", f.read())
    broken = []
    for target in LINK.findall(text):
        if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
            continue
        file_part, _, anchor = target.partition("#")
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) \
            if file_part else path
        if not os.path.exists(resolved):
            broken.append((target, "no such file"))
        elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
            broken.append((target, "no such section"))
    return broken


class DocLinks(unittest.TestCase):
    def test_every_relative_link_resolves(self):
        files = doc_files()
        self.assertGreater(len(files), 5)
        problems = [f"{os.path.relpath(p, ROOT)}: {t} ({why})"
                    for p in files for t, why in broken_links(p)]
        self.assertEqual(problems, [], "\n".join(problems))

    def test_the_checker_finds_a_broken_link(self):
        tmp = os.path.join(os.environ.get("TMPDIR", "/tmp"), "t2m_doc_links_probe.md")
        with open(tmp, "w") as f:
            f.write("# Top\n[ok](#top) [gone](missing.md) [bad](#nowhere)\n")
        try:
            self.assertEqual(broken_links(tmp), [("missing.md", "no such file"),
                                                 ("#nowhere", "no such section")])
        finally:
            os.remove(tmp)

    def test_cli_md_names_every_subcommand(self):
        binary = os.environ.get("T2M_BIN")
        if not binary:
            self.skipTest("T2M_BIN is not set")
        help_text = subprocess.run([binary, "--help"], capture_output=True, text=True,
                                   check=True).stdout
        listed = re.findall(r"^  ([a-z][a-z0-9-]*) {2,}", help_text.split("Subcommands:")[1],
                            re.M)
        self.assertGreater(len(listed), 10)
        with open(os.path.join(ROOT, "docs", "cli.md")) as f:
            cli = f.read()
        missing = [c for c in listed if not re.search(rf"tac2motion +{re.escape(c)}\b", cli)]
        self.assertEqual(missing, [], f"docs/cli.md does not name: {missing}")


if __name__ == "__main__":
    unittest.main()
