"""Generic helpers: sweep sizing and comparisons, hand polygons, polygon families."""
