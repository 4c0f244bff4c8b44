# fit: filled in by its issue.
