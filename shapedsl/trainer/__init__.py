"""The recognition networks (ShapeLib section 5): see trainer/README.md."""
