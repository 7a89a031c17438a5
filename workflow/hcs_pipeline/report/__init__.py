"""The report: builder (the template's context from the analysis's tables) and plots (the figures)."""
