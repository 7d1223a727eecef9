# fem: see docs/architecture.md
