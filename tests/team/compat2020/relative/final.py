from pkg import api
import _record

_record.record(api.answer())
