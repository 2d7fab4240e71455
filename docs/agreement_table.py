"""Regenerate the backend-agreement table of ``docs/validation.md``.

Run: ``python docs/agreement_table.py`` (about ten seconds on 2 cores). Replaces the block
between ``<!-- backend-table:start -->`` and ``<!-- backend-table:end -->``.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from vivgym.envs.agreement import backend_agreement  # noqa: E402

START, END = "<!-- backend-table:start -->", "<!-- backend-table:end -->"


def main() -> None:
    lines = [START, "",
             "| scenario | actions | ROM mean A | slow-flow mean A | difference | worst episode |",
             "|---|---|---:|---:|---:|---:|"]
    for r in backend_agreement():
        lines.append(f"| {r['scenario']} | {r['policy']} | {r['rom']:.5f} | {r['slow']:.5f} | "
                     f"{100 * r['difference']:+.1f} % | {100 * r['worst_episode']:.1f} % |")
        print(lines[-1], flush=True)
    lines += ["", END]
    path = ROOT / "docs" / "validation.md"
    text = path.read_text()
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    path.write_text(head + "\n".join(lines) + tail)


if __name__ == "__main__":
    main()
