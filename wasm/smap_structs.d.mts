// TypeScript declarations of smap_structs.mjs: C struct layouts in the wasm heap.

/** A C scalar type as laid out by wasm32 (size_t and pointers are 4 bytes). */
export type ScalarType = 'i32' | 'u32' | 'size' | 'ptr' | 'i64' | 'u64' | 'f32' | 'f64';

/** One field of a struct layout. */
export interface StructField<Name extends string = string> {
    /** The JS name of the field (the C name in camelCase for the header's structs). */
    name: Name;
    /** The field's C name. */
    cName: string;
    /** The field's C type: a scalar, or the C name of a nested struct. */
    type: ScalarType | string;
    /** Byte offset of the field within the struct. */
    offset: number;
    /** Number of elements (> 1 for a C array, read and written as an array). */
    count: number;
    /** The layout of a nested struct, else undefined. */
    struct?: StructLayout;
}

/** A C struct layout: one of include/smap.h (headerStruct) or described by hand (defineStruct). */
export interface StructLayout<Name extends string = string> {
    /** The C name of a header struct ('' for defineStruct's). */
    name: string;
    /** The fields in declaration order, with their offsets. */
    fields: StructField<Name>[];
    /** sizeof the struct, padded to its alignment. */
    size: number;
    /** alignof the struct. */
    align: number;
}

/** Describes a C struct by hand: [['name', 'type'], ...] in declaration order (C layout rules of wasm32). */
export declare function defineStruct<const Fields extends readonly (readonly [string, ScalarType])[]>(
    fields: Fields): StructLayout<Fields[number][0]>;

/** The layout of a struct of include/smap.h by its C name, e.g. 'smap_disk_map_options'. */
export declare function headerStruct(cName: `smap_${string}`): StructLayout;

/** The byte size and alignment of each scalar type. */
export declare const TYPES: Readonly<Record<ScalarType, { size: number; align: number }>>;

/** A generated layout table, as smap_layouts.mjs exports it (C field names). */
export type LayoutTable = Readonly<Record<string, {
    size: number;
    align: number;
    fields: readonly { name: string; type: string; offset: number; count: number }[];
}>>;

/** The struct cName of a generated layout table, with JS (camelCase) field names. */
export declare function structFromLayouts(table: LayoutTable, cName: string): StructLayout;

/** Views of one memory, as SmapRuntime.heap gives them. */
export interface HeapLike {
    buffer: ArrayBufferLike;
    u8: Uint8Array;
    i32: Int32Array;
    u32: Uint32Array;
    f32: Float32Array;
    f64: Float64Array;
}

/** Reads a scalar of the given type at ptr (64-bit integers as Numbers). */
export declare function readScalar(heap: HeapLike, type: ScalarType, ptr: number): number;
/** Writes a scalar of the given type at ptr. */
export declare function writeScalar(heap: HeapLike, type: ScalarType, ptr: number, value: number | bigint): void;
/** The struct at ptr as an object by JS field names (struct_size left out). */
export declare function readStruct(heap: HeapLike, struct: StructLayout, ptr: number): Record<string, any>;
/** Writes the fields values names (never struct_size) and leaves the others as they are. */
export declare function writeFields(heap: HeapLike, struct: StructLayout, ptr: number, values?: Record<string, unknown>): void;
/** Zeroes an output struct; a struct_size field gets the struct's size. */
export declare function initOutput(heap: HeapLike, struct: StructLayout, ptr: number): void;
