"""Solver tests: each algorithm against the brute forces, the references and stored routes."""
