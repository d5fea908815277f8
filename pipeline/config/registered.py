"""A schema union read from a registry when a file is validated, so that a class registered
after the schema was built (from outside the package too) is a member: one line in the registry."""
from __future__ import annotations

from typing import Annotated, Union

from pydantic import BaseModel, Field, TypeAdapter
from pydantic_core import core_schema


class Registered:
    """Pydantic metadata: ``Annotated[Base, Registered(REGISTRY, "type")]`` validates as the union
    of ``REGISTRY``'s classes tagged by the field ``tag``, as the registry is at validation (its
    errors and JSON Schema are the tagged union's)."""

    def __init__(self, registry: dict[str, type[BaseModel]], tag: str):
        self.registry = registry
        self.tag = tag
        self._built: tuple[tuple, TypeAdapter] | None = None

    def union(self):
        """The registry's classes now, as a union tagged by ``tag``."""
        return Annotated[Union[tuple(self.registry.values())], Field(discriminator=self.tag)]

    def adapter(self) -> TypeAdapter:
        """A ``TypeAdapter`` of :meth:`union`, rebuilt when the registry has changed."""
        members = tuple(self.registry.values())
        if self._built is None or self._built[0] != members:
            for member in members:  # built (a schema may defer it), so that each serialises by its own class
                member.model_rebuild()
            self._built = (members, TypeAdapter(self.union()))
        return self._built[1]

    def __get_pydantic_core_schema__(self, source, handler) -> core_schema.CoreSchema:
        def validate(value, info):
            return self.adapter().validate_python(value, context=info.context)

        return core_schema.with_info_plain_validator_function(validate)

    def __get_pydantic_json_schema__(self, schema, handler):
        return handler(self.adapter().core_schema)
