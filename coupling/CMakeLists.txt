# coupling: see docs/architecture.md
