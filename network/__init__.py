"""The typed behavior network: node and link kinds, node types with their ports
and parameters, the builder, validation, the file format, the built-in Dante II
network and wiring diagrams.

This is the bottom layer: it imports nothing else of gaitnet's, and every other
layer reads the ``Network`` it builds.
"""

from gaitnet.network.builder import NetworkBuilder
from gaitnet.network.catalog import BUILTIN_TYPES
from gaitnet.network.dante2 import DEFAULT_VARIANT, VARIANTS, dante2
from gaitnet.network.document import canonical, fingerprint
from gaitnet.network.errors import FileFormatError, NetworkError, SchemaError, ValidationError
from gaitnet.network.atomic import write_atomic
from gaitnet.network.fileformat import dumps, load_network, loads, node_link, save_network
from gaitnet.network.graph import Link, Network, Node, Robot
from gaitnet.network.kinds import LinkKind, NodeKind, SignalMode
from gaitnet.network.render import diagram, render
from gaitnet.network.safe_text import printable, slug
from gaitnet.network.types import NodeType, OutputPort, Parameter
from gaitnet.network.validate import problems, validate

__all__ = [
    "BUILTIN_TYPES", "DEFAULT_VARIANT", "FileFormatError", "Link", "LinkKind", "Network",
    "NetworkBuilder", "NetworkError", "Node", "NodeKind", "NodeType", "OutputPort", "Parameter",
    "Robot", "SchemaError", "SignalMode", "VARIANTS", "ValidationError", "dante2", "diagram",
    "canonical", "dumps", "fingerprint", "load_network", "loads", "node_link", "printable", "problems", "render", "save_network",
    "slug", "validate", "write_atomic",
]
