// Types for ./check-dist.mjs (plain ESM so that Node runs it without a loader), for its test.

/** The string a production build must not contain. */
export declare const DEBUG_HOOK: string;

/**
 * The scripts and pages under `dir` that mention the debug hook, relative to `dir`. Throws when
 * `dir` holds no script at all.
 */
export declare function filesWithDebugHook(dir: string): string[];

/**
 * What is wrong with `dir`'s host headers file `_headers`, or null: it must exist and send
 * index.html's Content-Security-Policy followed by frame-ancestors.
 */
export declare function headersProblem(dir: string): string | null;
