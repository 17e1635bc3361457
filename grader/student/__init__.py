"""What a student runs besides ``massspring grade``: watching a folder while editing (watch)
and packing the four files for hand-in (pack)."""
