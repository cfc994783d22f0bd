"""Seed shapes: importers for real part-annotated data and the seed shape file format."""
