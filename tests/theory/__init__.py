"""Checks of the lemmas, theorems and conjectures of docs/theory/, and the Python programmes
built on them."""
