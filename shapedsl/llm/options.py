"""A command's settings, their defaults and their precedence, in one place.

A setting can come from three layers: an option given on the command line beats the
``--config`` TOML file, and the file beats the default.  The defaults are the fields of the
dataclass each TOML table fills (for ``shapedsl design``: :class:`~shapedsl.llm.run.Models`,
:class:`~shapedsl.llm.client.ClientConfig`, :class:`~shapedsl.llm.run.Settings`); the click
options take their defaults from there (:meth:`Layers.default`), so ``--help`` shows the values
that apply.  Whether an option was given is click's parameter source, not its value: ``--k-apps
5`` beats ``k_apps = 3`` in the file although 5 is the default.  A file's value for a key that
an option also sets passes the option's type (its range), as the option's would.
"""
from __future__ import annotations

import dataclasses
import os
import tomllib
from dataclasses import dataclass
from typing import Any, Mapping

import click
from click.core import ParameterSource

from shapedsl.llm.client import ClientConfig
from shapedsl.llm.run import Models, Settings

# a value from these sources was given by the user; DEFAULT and DEFAULT_MAP were not
_GIVEN = (ParameterSource.COMMANDLINE, ParameterSource.ENVIRONMENT, ParameterSource.PROMPT)


class ConfigError(ValueError):
    """A --config file that cannot be read or names what the command does not know."""


@dataclass(frozen=True)
class Layers:
    tables: Mapping[str, type]                    # TOML table -> the dataclass it fills (its fields: the defaults)
    options: Mapping[str, tuple[str, str]]        # click parameter name -> (table, key) it also sets
    environment: Mapping[tuple[str, str], str]    # (table, key) -> the variable its default is read from

    def default(self, option: str) -> Any:
        """The default of an option: its table's dataclass field."""
        table, key = self.options[option]
        field = next(f for f in dataclasses.fields(self.tables[table]) if f.name == key)
        return field.default

    def read(self, path: str | None) -> dict:
        """The tables of a TOML file ({} without one)."""
        if path is None:
            return {}
        try:
            with open(path, "rb") as fh:
                cfg = tomllib.load(fh)
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise ConfigError(str(exc)) from None
        unknown = sorted(set(cfg) - set(self.tables))
        if unknown:
            raise ConfigError(f"unknown table(s) {', '.join(unknown)} (known: {', '.join(sorted(self.tables))})")
        bad = sorted(t for t, v in cfg.items() if not isinstance(v, dict))
        if bad:
            raise ConfigError(f"{', '.join(bad)} must be a table ([{bad[0]}])")
        return cfg

    def values(self, ctx: click.Context, cfg: Mapping[str, Mapping]) -> dict[str, dict]:
        """Each table's keys after the precedence: command line > file > default (left out)."""
        out = {table: dict(cfg.get(table, {})) for table in self.tables}
        params = {p.name: p for p in ctx.command.params}
        for option, (table, key) in self.options.items():
            if ctx.get_parameter_source(option) in _GIVEN:
                out[table][key] = ctx.params[option]
            elif key in out[table]:
                try:
                    out[table][key] = params[option].type_cast_value(ctx, out[table][key])
                except click.BadParameter as exc:
                    raise ConfigError(f"[{table}] {key}: {exc.message}") from None
        for (table, key), variable in self.environment.items():
            if not out[table].get(key) and os.environ.get(variable):
                out[table][key] = os.environ[variable]
        return out

    def build(self, ctx: click.Context, cfg: Mapping[str, Mapping]) -> dict[str, Any]:
        """Each table's dataclass, filled by :meth:`values`."""
        values = self.values(ctx, cfg)
        try:
            return {table: cls(**values[table]) for table, cls in self.tables.items()}
        except TypeError as exc:            # a key the table does not know
            raise ConfigError(str(exc)) from None


DESIGN = Layers(
    tables={"models": Models, "client": ClientConfig, "pipeline": Settings},
    options={"model": ("models", "default"), "vlm_model": ("models", "describe"),
             "model_apps_extra": ("models", "apps_extra"),
             "base_url": ("client", "base_url"), "timeout": ("client", "timeout"), "retries": ("client", "retries"),
             "concurrency": ("client", "concurrency"), "max_calls": ("client", "max_calls"),
             "max_total_tokens": ("client", "max_tokens"),
             "k_apps": ("pipeline", "k_apps"), "k_impls": ("pipeline", "k_impls"),
             "repair_rounds": ("pipeline", "repair_rounds"), "sampler_rounds": ("pipeline", "sampler_rounds")},
    environment={("models", "default"): "SHAPEDSL_MODEL"},
)
