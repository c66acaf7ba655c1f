"""orthowatch's test suite (README.md in this folder). A package, with one subpackage per layer,
so that helpers import as ``tests.<layer>.<module>``."""
