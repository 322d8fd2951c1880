"""Every relative link of the project's Markdown (README, CHANGELOG, docs/, benchmarks/) names a
file that exists, and a link to a heading of a Markdown file names a heading it has (GitHub's
anchors), so that moving a doc cannot leave a dangling link behind."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LINK = re.compile(r"\]\(([^)\s]+)\)|^\[[^\]]+\]:\s*(\S+)", re.M)


def pages() -> list[Path]:
    found = [ROOT / "README.md", ROOT / "CHANGELOG.md", *ROOT.glob("docs/**/*.md"), *ROOT.glob("benchmarks/**/*.md")]
    return sorted(p for p in found if p.is_file() and "api" not in p.relative_to(ROOT).parts[:2])


def anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces to dashes."""
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    heads = re.findall(r"^#+ (.+)$", text, re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in heads}


def broken() -> list[str]:
    wrong = []
    for page in pages():
        text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
        for m in LINK.finditer(text):
            target = m.group(1) or m.group(2)
            if re.match(r"[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            file = (page.parent / path).resolve() if path else page
            where = f"{page.relative_to(ROOT)}: {target}"
            if not file.exists():
                wrong.append(where + " (no such file)")
            elif anchor and file.suffix == ".md" and anchor not in anchors(file):
                wrong.append(where + " (no such heading)")
    return wrong


def test_every_relative_link_resolves():
    wrong = broken()
    assert not wrong, "dangling links:\n" + "\n".join(wrong)
