"""Results as values, and rendering them: terminal text, Markdown feedback, Gradescope's JSON."""
