"""Stage 0: each seed shape is rendered and the VLM describes its parts; the answer becomes the
shape file's ``description``."""
from __future__ import annotations

import dataclasses

from shapedsl.llm import prompts
from shapedsl.llm.run import Run
from shapedsl.llm.shapes import data_url, load_shapes, part_list
from shapedsl.seeds.importers import write_shape

MAX_DESCRIPTION = 2000


def describe_messages(category: str, shape) -> list:
    text = prompts.render("describe.txt", category=category, parts=part_list(shape))
    return [prompts.system(), prompts.user([{"type": "text", "text": text},
                                            {"type": "image_url", "image_url": {"url": data_url(shape)}}])]


def run(r: Run) -> dict:
    shapes = load_shapes(r.out / "shapes")

    def one(sid: str) -> str:
        if r.done("describe", sid):
            return "skipped"
        shape = shapes[sid]
        reply = r.ask(f"describe/{sid}", "describe", describe_messages(r.category, shape))
        text = " ".join(reply.content.replace("```", " ").split())[:MAX_DESCRIPTION]
        note = None
        if not text:
            note = "the VLM gave an empty description: the shape keeps its old one"
            text = shape.description
        write_shape(dataclasses.replace(shape, description=text), r.out / "shapes" / f"{sid}.json")
        r.record("describe", sid, {"description": text, "note": note})
        return "described"

    done = r.map(one, sorted(shapes), "describe")
    return {"shapes": len(shapes), "described": done.count("described")}
