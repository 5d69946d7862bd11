# reports/: owned by the reports layer (issue 6)
