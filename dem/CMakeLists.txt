# dem: see docs/architecture.md
