"""Figures, tables and findings of a teleopsim sweep; tools/report.py is the entry point."""

import matplotlib

matplotlib.use("Agg")


