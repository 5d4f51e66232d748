
""" A client library for accessing ProFeaSM fall-prediction service """
from .client import AuthenticatedClient, Client

__all__ = (
    "AuthenticatedClient",
    "Client",
)
