"""The independent brute forces (no orthowatch code) and their self-tests."""
