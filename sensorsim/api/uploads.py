"""Streaming a multipart upload straight into the scene store.

Starlette's own form parser spools the whole body to a temporary file before the handler runs,
so a size limit could only be checked afterwards. Here the body is fed chunk by chunk to
python-multipart's streaming parser and the bytes of the ``file`` field go straight into the
store's temporary file, which refuses them (413) as soon as the limit is passed. Other form
fields are read and thrown away.
"""

from __future__ import annotations

from typing import Any

from python_multipart.exceptions import MultipartParseError
from python_multipart.multipart import MultipartParser, parse_options_header
from starlette.requests import Request

from sensorsim.errors import InvalidInputError, LimitExceededError, MalformedRequestError, UnsupportedMediaError
from sensorsim.service.store import PendingUpload, SceneStore

#: bytes of multipart framing (boundaries, part headers, other small fields) allowed on top of
#: the file itself when a Content-Length is checked before reading
FRAMING_ALLOWANCE = 64 * 1024

FILE_FIELD = "file"


class _FilePartReader:
    """Callbacks for MultipartParser that route the ``file`` part into a PendingUpload."""

    def __init__(self, store: SceneStore):
        self.store = store
        self.upload: PendingUpload | None = None
        self.file_parts = 0
        self.file_complete = False
        self.ended = False
        self._header_field = b""
        self._header_value = b""
        self._headers: dict[bytes, bytes] = {}
        self._in_file = False

    def callbacks(self) -> Any:  # python-multipart's MultipartCallbacks
        return {
            "on_part_begin": self._part_begin,
            "on_header_field": self._header_field_data,
            "on_header_value": self._header_value_data,
            "on_header_end": self._header_end,
            "on_headers_finished": self._headers_finished,
            "on_part_data": self._part_data,
            "on_part_end": self._part_end,
            "on_end": self._end,
        }

    def _part_begin(self) -> None:
        self._headers = {}
        self._header_field = self._header_value = b""
        self._in_file = False

    def _header_field_data(self, data: bytes, start: int, end: int) -> None:
        self._header_field += data[start:end]

    def _header_value_data(self, data: bytes, start: int, end: int) -> None:
        self._header_value += data[start:end]

    def _header_end(self) -> None:
        self._headers[self._header_field.strip().lower()] = self._header_value.strip()
        self._header_field = self._header_value = b""

    def _headers_finished(self) -> None:
        disposition, options = parse_options_header(self._headers.get(b"content-disposition", b""))
        name = options.get(b"name", b"").decode("utf-8", errors="replace")
        if name != FILE_FIELD:
            return
        self.file_parts += 1
        if self.file_parts > 1:
            raise InvalidInputError(FILE_FIELD, "give exactly one multipart field 'file', got several")
        raw_name = options.get(b"filename")
        file_name = raw_name.decode("utf-8", errors="replace") if raw_name is not None else None
        self.upload = self.store.begin_upload(file_name)
        self._in_file = True

    def _part_data(self, data: bytes, start: int, end: int) -> None:
        if self._in_file and self.upload is not None:
            self.upload.write(data[start:end])

    def _part_end(self) -> None:
        if self._in_file:
            self.file_complete = True
        self._in_file = False

    def _end(self) -> None:
        self.ended = True

    def abort(self) -> None:
        if self.upload is not None:
            self.upload.abort()


async def receive_upload(request: Request, store: SceneStore) -> PendingUpload:
    """Read a ``multipart/form-data`` body whose field ``file`` holds a mesh into the store.

    Returns the finished PendingUpload (not yet committed). Raises UnsupportedMediaError (not
    multipart), MalformedRequestError (broken multipart), InvalidInputError (no ``file`` field),
    LimitExceededError (too large: by Content-Length before reading, or while reading, the file
    and the whole body alike). On any failure, including the client hanging up, the partial file
    is removed.
    """
    kind, params = parse_options_header(request.headers.get("content-type", ""))
    if kind != b"multipart/form-data":
        shown = kind.decode("latin-1") or "none"
        raise UnsupportedMediaError(
            "Content-Type", f"upload the mesh as multipart/form-data with a field 'file', got content type {shown!r}"
        )
    boundary = params.get(b"boundary")
    if not boundary:
        raise MalformedRequestError("Content-Type", "multipart/form-data needs a boundary parameter")
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > store.max_upload_bytes + FRAMING_ALLOWANCE:
        raise LimitExceededError(
            FILE_FIELD,
            f"the upload ({declared} bytes) is larger than the limit of {store.max_upload_bytes} bytes",
            limit=store.max_upload_bytes,
            value=int(declared),
        )

    reader = _FilePartReader(store)
    parser = MultipartParser(boundary, callbacks=reader.callbacks())
    body_limit = store.max_upload_bytes + FRAMING_ALLOWANCE
    received = 0
    try:
        async for chunk in request.stream():
            received += len(chunk)
            if received > body_limit:  # a body without Content-Length, mostly not the file
                raise LimitExceededError(
                    FILE_FIELD,
                    f"the upload is larger than the limit of {store.max_upload_bytes} bytes",
                    limit=store.max_upload_bytes,
                    value=received,
                )
            if chunk:
                parser.write(chunk)
        parser.finalize()
    except MultipartParseError as error:
        reader.abort()
        raise MalformedRequestError("body", f"the multipart body does not parse: {error}") from None
    except BaseException:
        reader.abort()
        raise
    if reader.upload is None:
        raise InvalidInputError(FILE_FIELD, "the multipart body has no field 'file' (the mesh to store)")
    if not reader.file_complete or not reader.ended:
        reader.abort()
        raise MalformedRequestError("body", "the multipart body ends before its closing boundary")
    return reader.upload


def upload_openapi() -> dict[str, Any]:
    """The request body of ``POST /v1/scenes`` for the OpenAPI document (the route reads the body
    itself, so FastAPI cannot infer it)."""
    return {
        "requestBody": {
            "required": True,
            "content": {
                "multipart/form-data": {
                    "schema": {
                        "type": "object",
                        "required": [FILE_FIELD],
                        "properties": {
                            FILE_FIELD: {
                                "type": "string",
                                "format": "binary",
                                "minLength": 1,
                                "description": "the mesh: OBJ, PLY, STL, GLB or glTF (embedded buffers); "
                                "the file name's extension, or else the content, tells the format",
                            }
                        },
                    }
                }
            },
        }
    }
