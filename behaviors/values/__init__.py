"""Field value types: checking, JSON, and LCM conversion."""
