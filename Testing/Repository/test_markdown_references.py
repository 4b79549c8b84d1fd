"""Every Markdown document the repository cites is in the repository.

A clone must be readable on its own: a comment or a guide that names a Markdown file
(<name>.md: bare, as a path relative to the citing file, or as a path from the
repository root) must find that file here, and a citation of a section in the form
`<name>.md, "Heading"` or `<name>.md, section "Heading"` must find that heading in it.
Scans the files git knows (tracked, and untracked ones that are not ignored), skipping
binary files; outside a git checkout (a source archive) the test is skipped.

Usage: test_markdown_references.py SOURCE_DIR
"""

import os
import re
import subprocess
import sys

# A name ending in .md, with any leading folders; not part of a longer word or path.
REFERENCE = re.compile(r"(?<![\w./-])((?:\.\.?/|[\w.-]+/)*[\w.-]+\.md)(?![\w-])")
# A section cited right after the document: `<name>.md`, "Heading" or <name>.md, section "Heading".
SECTION = re.compile(r"([\w./-]+\.md)`?\)?,\s+(?:section\s+)?\"([^\"]+)\"")
HEADING = re.compile(r"^#+\s+(.*?)\s*#*\s*$")


SKIPPED = 77  # the test's SKIP_RETURN_CODE


def repository_files(root):
    try:
        listed = subprocess.run(
            ["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            check=True, capture_output=True).stdout.decode()
    except (OSError, subprocess.CalledProcessError) as error:
        print(f"skipped: {root} is not a git checkout ({error})")
        sys.exit(SKIPPED)
    paths = (path for path in listed.split("\0") if path)
    return {path for path in paths if os.path.isfile(os.path.join(root, path))}


def read_text(path):
    with open(path, "rb") as stream:
        data = stream.read()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def resolve(reference, citing, files):
    """The repository path `reference` names from file `citing`, or None."""
    candidates = [
        os.path.normpath(os.path.join(os.path.dirname(citing), reference)),
        os.path.normpath(reference),
    ]
    for candidate in candidates:
        if candidate in files:
            return candidate
    # A bare name or a partial path (vtk-defects/README.md): a unique file ending in it.
    matches = [path for path in files if path == reference or path.endswith("/" + reference)]
    return matches[0] if len(matches) == 1 else None


def headings(text):
    return {match.group(1) for line in text.splitlines() if (match := HEADING.match(line))}


def citation_problems(root, path, text, files):
    """The citations of file `path` (contents `text`) that do not resolve, and a count."""
    problems = []
    count = 0
    for number, line in enumerate(text.splitlines(), 1):
        for match in REFERENCE.finditer(line):
            count += 1
            if resolve(match.group(1), path, files) is None:
                problems.append(f"{path}:{number}: cites {match.group(1)}, "
                                "which is not in the repository")
        for match in SECTION.finditer(line):
            target = resolve(match.group(1), path, files)
            if target is not None and match.group(2) not in headings(
                    read_text(os.path.join(root, target))):
                problems.append(f"{path}:{number}: cites section \"{match.group(2)}\" of "
                                f"{target}, which has no such heading")
    return problems, count


def main():
    root = os.path.abspath(sys.argv[1])
    files = repository_files(root)
    markdown = [path for path in files if path.endswith(".md")]
    if len(markdown) < 5:
        sys.exit(f"only {len(markdown)} Markdown files found under {root}: wrong folder?")

    problems = []
    citations = 0
    for path in sorted(files):
        text = read_text(os.path.join(root, path))
        if text is not None:
            found, count = citation_problems(root, path, text, files)
            problems += found
            citations += count
    for problem in problems:
        print(problem)
    print(f"{len(files)} files, {citations} Markdown citations, {len(problems)} unresolved")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
