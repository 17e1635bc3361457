"""The scene oracle: reference runs, stored reference data, composing a candidate's steps, comparing."""
