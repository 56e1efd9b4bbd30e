"""Data shipped with eme121: the course page the book is built from."""
