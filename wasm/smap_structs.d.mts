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
