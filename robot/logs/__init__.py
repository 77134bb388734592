"""Recording, replaying and converting LCM logs of the stack."""
