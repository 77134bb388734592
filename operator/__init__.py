"""The Dear PyGui operator app (imported as operator_ui)."""
