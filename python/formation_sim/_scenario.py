"""The resolved scenario (the `resolved_yaml` root attribute) as a dict: python3-yaml when
installed, else the small reader of _yaml_fallback."""
import re

from . import _yaml_fallback

# YAML 1.2 floats such as 1e-10 (no dot), which PyYAML's YAML 1.1 rules leave as strings.
_FLOAT_12 = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")


def _loader():
    import yaml  # python3-yaml

    class Loader(yaml.SafeLoader):
        pass

    Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12,
                                 list("-+0123456789."))
    return Loader, yaml.YAMLError


def parse(text, path):
    """The YAML text as a dict; ValueError naming path when it is not a YAML map."""
    try:
        loader, yaml_error = _loader()
    except ImportError:
        loader = yaml_error = None
    errors = (ValueError,) if yaml_error is None else (ValueError, yaml_error)
    try:
        if loader is None:
            doc = _yaml_fallback.parse_document(text)
        else:
            import yaml
            doc = yaml.load(text, Loader=loader)   # a SafeLoader: no arbitrary objects
    except errors as err:
        raise ValueError(f"{path}: root attribute resolved_yaml is not readable YAML: "
                         f"{err}") from err
    if doc is None:
        return {}
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: root attribute resolved_yaml is not a YAML map "
                         f"(found {type(doc).__name__})")
    return doc
