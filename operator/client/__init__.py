"""Headless operator tools built on the same replica code as the operator app."""
