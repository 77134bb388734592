"""Command-line tools over behavior files."""
