"""The baseline for start-up: a minimal Typer app with one command, as small as
an app can be. ``table`` prints a one-row Rich table, ``line`` one line."""

import typer

app = typer.Typer()


@app.command()
def table(height: str = "100"):
    from rich.console import Console
    from rich.table import Table

    t = Table()
    t.add_column("height")
    t.add_row(height)
    Console().print(t)


@app.command()
def line(height: str = "100"):
    print(f'{{"height": {height}}}')


if __name__ == "__main__":
    app()
