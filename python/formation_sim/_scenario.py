"""The resolved scenario (the `resolved_yaml` root attribute) as a dict, read with PyYAML
(Debian's python3-yaml)."""
import re

import yaml

# YAML 1.2 floats such as 1e-10 (no dot), which PyYAML's YAML 1.1 rules leave as strings.
_FLOAT_12 = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")


class _Loader(yaml.SafeLoader):   # a SafeLoader: no arbitrary objects
    pass


_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))


def parse(text, path):
    """The YAML text as a dict; ValueError naming path when it is not a YAML map."""
    try:
        doc = yaml.load(text, Loader=_Loader)
    except (ValueError, yaml.YAMLError) as err:
        raise ValueError(f"{path}: root attribute resolved_yaml is not readable YAML: "
                         f"{err}") from err
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: root attribute resolved_yaml is not a YAML map "
                         f"(found {type(doc).__name__})")
    return doc
