# hardware: filled in by its issue.
