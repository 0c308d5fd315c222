"""The typed behavior network: node and link kinds, node types with their ports
and parameters, the builder, validation, the file format, the built-in Dante II
network and wiring diagrams.

This is the bottom layer: it imports nothing else of gaitnet's, and every other
layer reads the ``Network`` it builds.
"""

from .builder import NetworkBuilder
from .catalog import BUILTIN_TYPES
from .dante2 import DEFAULT_VARIANT, VARIANTS, dante2
from .document import canonical, fingerprint
from .errors import FileFormatError, NetworkError, SchemaError, ValidationError
from .atomic import write_atomic
from .fileformat import dumps, load_network, loads, node_link, save_network
from .graph import Link, Network, Node, Robot
from .kinds import LinkKind, NodeKind, SignalMode
from .render import diagram, render
from .safe_text import printable, slug
from .types import NodeType, OutputPort, Parameter
from .validate import problems, validate

__all__ = [
    "BUILTIN_TYPES", "DEFAULT_VARIANT", "FileFormatError", "Link", "LinkKind", "Network",
    "NetworkBuilder", "NetworkError", "Node", "NodeKind", "NodeType", "OutputPort", "Parameter",
    "Robot", "SchemaError", "SignalMode", "VARIANTS", "ValidationError", "dante2", "diagram",
    "canonical", "dumps", "fingerprint", "load_network", "loads", "node_link", "printable", "problems", "render", "save_network",
    "slug", "validate", "write_atomic",
]
