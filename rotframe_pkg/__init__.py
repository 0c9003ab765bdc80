"""rotframe: dynamics on the rotating Earth (see ``rotframe.core`` and ``rotframe.cli``)."""

__version__ = "0.1.0"
