"""MkDocs hook: the "All commands" page (commands.md), generated from the command line itself.

Each verb's ``--help`` text is rendered as click prints it, so the page lists exactly the verbs
and options of the installed workbench; a verb added to the command line appears here without
an edit. The pages that explain a verb at length are linked from its heading (:data:`PAGES`).
"""

from __future__ import annotations

from typing import Any

__all__ = ["on_files", "render", "PAGE", "PAGES"]

PAGE = "commands.md"
#: the page that explains a verb at length
PAGES = {
    "check": "results.md",
    "report": "report.md",
    "audit": "audit.md",
    "history": "audit.md",
    "sweep": "sweep.md",
    "gain": "gain.md",
    "uncertainty": "uncertainty.md",
    "import-jsbsim": "jsbsim.md",
    "aeroelastic": "planform.md",
    "requirements": "catalogue.md",
    "explain": "catalogue.md",
    "validate": "aircraft-file.md",
    "tf": "models.md",
    "modes": "models.md",
}


def on_files(files: Any, config: Any) -> Any:
    from mkdocs.structure.files import File

    files.append(File.generated(config, PAGE, content=render()))
    return files


def render() -> str:
    import click

    from workbench.cli.main import cli

    ctx = click.Context(cli, info_name="workbench")
    out = [
        "# All commands\n",
        "Generated from the command line's own help (`workbench VERB --help`) when the site is "
        "built. Every command exits 0 on success, 1 where a result says so (`check --strict`, an "
        "`audit` that found a regression) and 2 on unusable input, with one line on stderr naming "
        "the file, condition and key, and nothing written.\n",
    ]
    for name in cli.list_commands(ctx):
        command = cli.get_command(ctx, name)
        if command is None:
            continue
        text = command.get_help(click.Context(command, info_name=name, parent=ctx))
        more = f" ([more]({PAGES[name]}))" if name in PAGES else ""
        out.append(f"## `workbench {name}`{more}\n\n```text\n{text}\n```\n")
        sub = getattr(command, "commands", None)
        for sub_name, sub_cmd in (sub or {}).items():
            group_ctx = click.Context(command, info_name=name, parent=ctx)
            sub_ctx = click.Context(sub_cmd, info_name=sub_name, parent=group_ctx)
            out.append(f"### `workbench {name} {sub_name}`\n\n```text\n{sub_cmd.get_help(sub_ctx)}\n```\n")
    return "\n".join(out)


if __name__ == "__main__":
    print(render())
