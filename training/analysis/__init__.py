"""Analysis and diagnostic scripts (`python -m training.analysis.NAME`): they import
the library (training/, simulation/, worker/); nothing in the library imports them
(tests/test_architecture.py)."""
