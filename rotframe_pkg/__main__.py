"""``python -m rotframe``: the command line."""

from rotframe.cli.entry import main

if __name__ == "__main__":
    main()
