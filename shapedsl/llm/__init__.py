"""The LLM pipeline (ShapeLib stages a-c and the sampler): see llm/README.md."""
