//! The job's state changes as Lua scripts: Redis runs each one whole with nothing between
//! its commands, so a capacity check and the queueing it allows, or the last tile and the
//! job's end, can never be split by another API node or worker. They name keys beyond their
//! KEYS (a job's tiles), so they assume one Redis, not a cluster.

use redis::Script;
use std::sync::LazyLock;

// Each script is put together and hashed once per process, not per call (a worker runs the
// store script for every tile).
pub static SUBMIT: LazyLock<Script> = LazyLock::new(|| Script::new(SUBMIT_SRC));
pub static START: LazyLock<Script> = LazyLock::new(|| Script::new(START_SRC));
pub static STORE: LazyLock<Script> = LazyLock::new(|| Script::new(&store()));
pub static FAIL: LazyLock<Script> = LazyLock::new(|| Script::new(&fail()));
pub static CANCEL: LazyLock<Script> = LazyLock::new(|| Script::new(&cancel()));
pub static CACHED: LazyLock<Script> = LazyLock::new(|| Script::new(CACHED_SRC));

/// KEYS: active set, owner's active set, job hash, scene, stream, counters, epoch.
/// ARGV: capacity (0: none), owner's capacity (0: none), id, tiles, scene text, the id's
/// issue time (ms), then the job hash's field/value pairs. Returns 0 (queued), 1 (queue
/// full), 2 (owner busy).
const SUBMIT_SRC: &str = r#"
local cap, ocap = tonumber(ARGV[1]), tonumber(ARGV[2])
if cap > 0 and redis.call('SCARD', KEYS[1]) >= cap then return 1 end
if ocap > 0 and redis.call('SCARD', KEYS[2]) >= ocap then return 2 end
-- The first job of a data set marks when it began.
redis.call('SET', KEYS[7], ARGV[6], 'NX')
redis.call('SET', KEYS[4], ARGV[5])
local fields = {}
for i = 7, #ARGV do fields[#fields + 1] = ARGV[i] end
redis.call('HSET', KEYS[3], unpack(fields))
redis.call('SADD', KEYS[1], ARGV[3])
redis.call('SADD', KEYS[2], ARGV[3])
for i = 0, tonumber(ARGV[4]) - 1 do
  redis.call('XADD', KEYS[5], '*', 'job', ARGV[3], 'index', i)
end
redis.call('HINCRBY', KEYS[6], 'submitted', 1)
return 0
"#;

/// A worker takes a job's first tile: queued becomes running (a cancel that came first is
/// kept). KEYS: job hash. ARGV: now (ms). Returns the status after.
const START_SRC: &str = r#"
local s = redis.call('HGET', KEYS[1], 'status')
if s == 'queued' then
  redis.call('HSET', KEYS[1], 'status', 'running', 'started_ms', ARGV[1])
  return 'running'
end
return s
"#;

/// The end of a job, shared by the scripts below: out of the active sets, counted, kept for
/// its TTL. Expects `job` (hash key), `id`, `now`, `state`.
const END: &str = r#"
local function finish(job, id, now, state, counter)
  local owner = redis.call('HGET', job, 'owner') or ''
  redis.call('HSET', job, 'status', state, 'finished_ms', now)
  redis.call('SREM', 'raytree:active', id)
  redis.call('SREM', 'raytree:active:' .. owner, id)
  redis.call('HINCRBY', 'raytree:counters', counter, 1)
  local ttl = tonumber(redis.call('HGET', job, 'ttl_ms') or '3600000')
  redis.call('PEXPIRE', job, ttl)
  return ttl
end
"#;

/// A tile whose pixels were just stored (by a SET sent before this script on the same
/// connection: the pixels are not copied through Lua, which costs more than the rest of the
/// tile's Redis work): counted once (a tile done twice adds nothing), and with the last one
/// the job is done, its result cached and older results evicted past the memory bound.
/// KEYS: tile, done set, job hash. ARGV: tile TTL (ms), index, now (ms), job id, then
/// stat/value pairs. Returns 1 (counted), 0 (a duplicate), -1 (the pixels are not there: the
/// SET failed, and the tile is left to be rendered again).
fn store() -> String {
    END.to_owned()
        + r#"
if redis.call('EXISTS', KEYS[1]) == 0 then return -1 end
local added = redis.call('SADD', KEYS[2], ARGV[2])
redis.call('PEXPIRE', KEYS[2], ARGV[1])
if added == 0 then
  -- A duplicate may still be the one to end the job: its first worker died between
  -- counting the tile and ending the job.
  if redis.call('SCARD', KEYS[2]) < tonumber(redis.call('HGET', KEYS[3], 'tiles') or '0') then
    return 0
  end
end
for i = 5, #ARGV, 2 do
  if added == 1 then redis.call('HINCRBY', KEYS[3], ARGV[i], ARGV[i + 1]) end
end
local n = redis.call('SCARD', KEYS[2])
local tiles = tonumber(redis.call('HGET', KEYS[3], 'tiles') or '0')
if n < tiles or redis.call('HGET', KEYS[3], 'status') ~= 'running' then return added end
local id, now = ARGV[4], tonumber(ARGV[3])
local ttl = finish(KEYS[3], id, now, 'done', 'completed')
for i = 0, tiles - 1 do redis.call('PEXPIRE', 'raytree:tile:' .. id .. ':' .. i, ttl) end
redis.call('PEXPIRE', KEYS[2], ttl)
local key = redis.call('HGET', KEYS[3], 'key')
redis.call('PEXPIRE', 'raytree:scene:' .. key, ttl)
redis.call('SET', 'raytree:cache:' .. key, id, 'PX', ttl)
local w = tonumber(redis.call('HGET', KEYS[3], 'width'))
local h = tonumber(redis.call('HGET', KEYS[3], 'height'))
local bytes = w * h * 3
redis.call('ZADD', 'raytree:results', now, id)
redis.call('HSET', 'raytree:result_sizes', id, bytes .. ':' .. tiles)
redis.call('HINCRBY', 'raytree:counters', 'result_bytes', bytes)
-- Expired results leave the account; past the memory bound the oldest are evicted (never
-- this one).
local limit = tonumber(redis.call('HGET', KEYS[3], 'result_memory') or '0')
while true do
  local oldest = redis.call('ZRANGE', 'raytree:results', 0, 0, 'WITHSCORES')
  if #oldest == 0 then break end
  local oid, at = oldest[1], tonumber(oldest[2])
  local total = tonumber(redis.call('HGET', 'raytree:counters', 'result_bytes') or '0')
  local expired = at + ttl < now
  if not expired and (total <= limit or limit == 0 or oid == id) then break end
  redis.call('ZREM', 'raytree:results', oid)
  local size = redis.call('HGET', 'raytree:result_sizes', oid) or '0:0'
  redis.call('HDEL', 'raytree:result_sizes', oid)
  local b, t = string.match(size, '(%d+):(%d+)')
  redis.call('HINCRBY', 'raytree:counters', 'result_bytes', -tonumber(b))
  if not expired then
    for i = 0, tonumber(t) - 1 do redis.call('DEL', 'raytree:tile:' .. oid .. ':' .. i) end
    redis.call('DEL', 'raytree:job:' .. oid .. ':done')
    if redis.call('EXISTS', 'raytree:job:' .. oid) == 1 then
      redis.call('HSET', 'raytree:job:' .. oid, 'evicted', '1')
    end
    redis.call('HINCRBY', 'raytree:counters', 'evicted', 1)
  end
end
return added
"#
}

/// A job that cannot be rendered fails, saying why (once). KEYS: job hash. ARGV: now, id,
/// error, error code.
fn fail() -> String {
    END.to_owned()
        + r#"
local s = redis.call('HGET', KEYS[1], 'status')
if s ~= 'queued' and s ~= 'running' then return 0 end
finish(KEYS[1], ARGV[2], tonumber(ARGV[1]), 'failed', 'failed')
redis.call('HSET', KEYS[1], 'error', ARGV[3], 'error_code', ARGV[4])
return 1
"#
}

/// DELETE of a job. A queued or running one is cancelled (workers skip its tiles) and kept
/// a minute, marked deleted, for the event streams following it: returns 1. A finished one
/// is forgotten: 0. No record: -1; deleted already: -2. KEYS: job hash. ARGV: now, id.
fn cancel() -> String {
    END.to_owned()
        + r#"
local s = redis.call('HGET', KEYS[1], 'status')
if not s then return -1 end
if redis.call('HGET', KEYS[1], 'deleted') == '1' then return -2 end
if s == 'queued' or s == 'running' then
  finish(KEYS[1], ARGV[2], tonumber(ARGV[1]), 'cancelled', 'cancelled')
  redis.call('HSET', KEYS[1], 'deleted', '1')
  redis.call('PEXPIRE', KEYS[1], 60000)
  return 1
end
redis.call('DEL', KEYS[1])
return 0
"#
}

/// A job answered from the result cache: a new job record, done, whose pixels are those of
/// the job that rendered the scene. KEYS: cache entry, new job hash, epoch. ARGV: now,
/// owner, TTL (ms), the new id's issue time (ms). Returns 1 (a hit) or 0 (a miss); counts
/// either.
const CACHED_SRC: &str = r#"
local src = redis.call('GET', KEYS[1])
local job = src and ('raytree:job:' .. src)
if not src or redis.call('HGET', job, 'status') ~= 'done'
   or redis.call('HEXISTS', job, 'evicted') == 1 or redis.call('HEXISTS', job, 'deleted') == 1 then
  redis.call('HINCRBY', 'raytree:counters', 'cache_misses', 1)
  return 0
end
redis.call('SET', KEYS[3], ARGV[4], 'NX')
local f = redis.call('HGETALL', job)
local skip = {owner = true, submitted_ms = true, started_ms = true, finished_ms = true, ttl_ms = true}
local out = {}
for i = 1, #f, 2 do
  if not skip[f[i]] then out[#out + 1] = f[i]; out[#out + 1] = f[i + 1] end
end
redis.call('HSET', KEYS[2], unpack(out))
redis.call('HSET', KEYS[2], 'owner', ARGV[2], 'submitted_ms', ARGV[1], 'started_ms', ARGV[1],
  'finished_ms', ARGV[1], 'ttl_ms', ARGV[3], 'cached', '1', 'source', src)
redis.call('PEXPIRE', KEYS[2], ARGV[3])
redis.call('HINCRBY', 'raytree:counters', 'cache_hits', 1)
redis.call('HINCRBY', 'raytree:counters', 'submitted', 1)
return 1
"#;
