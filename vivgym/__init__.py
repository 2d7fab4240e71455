"""vivgym: Gymnasium environments for adaptive tuning of Stockbridge dampers on conductors."""

__version__ = "0.1.0"
