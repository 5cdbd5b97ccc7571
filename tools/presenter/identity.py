"""Who a request is from, as Voila's default (Jupyter Server's ``PasswordIdentityProvider``:
the token, or the login cookie it sets), and every page given Tornado's XSRF cookie.

Voila 0.5 never sets that cookie itself, yet the beacon its page sends when it is closed or
reloaded (a POST to ``voila/api/shutdown/<kernel id>``, to shut the page's kernel down) carries
the cookie's value as its ``_xsrf`` field, and Jupyter Server checks it on every POST that is
not token-authenticated: without the cookie the beacon is refused and the kernel stays until
culled (voila-dashboards/voila#1458). Rather than turning the check off, this provider sets the
cookie on the GET requests of a user it has recognised, through Jupyter Server's public
extension point (``--Voila.identity_provider_class``, an ``IdentityProvider`` whose
``get_user`` is given the request) and Tornado's public ``xsrf_token`` (reading it sets the
cookie when the request has none). Requests of other sites still fail the check: they can
neither read the cookie nor send it as a field.
"""

from __future__ import annotations

from jupyter_core.utils import ensure_async
from jupyter_server.auth.identity import PasswordIdentityProvider, User


class RoomIdentityProvider(PasswordIdentityProvider):
    """Jupyter Server's ``PasswordIdentityProvider``, which also gives a recognised user's
    browser Tornado's ``_xsrf`` cookie on a GET (a page, or its scripts), websockets aside."""

    async def get_user(self, handler) -> User | None:
        user = await ensure_async(super().get_user(handler))
        request = handler.request
        if (user is not None and request.method == "GET"
                and request.headers.get("Upgrade", "").lower() != "websocket"):
            handler.current_user = user  # Tornado's public setter; xsrf_token reads it
            handler.xsrf_token  # noqa: B018 -- sets the cookie if the request has none
        return user
