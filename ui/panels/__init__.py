"""Dock panels: each edits the scene document through ``doc.set`` and follows ``doc.changed``."""
