"""The behavior scene: objects the behaviors perceive and derive, shared with operators."""
